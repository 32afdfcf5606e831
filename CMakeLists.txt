cmake_minimum_required(VERSION 3.20)
project(skill_harness VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# ccache, when present, shares objects between build directories (release, asan, per-developer trees).
# With precompiled headers ccache caches only under this sloppiness (it cannot see the PCH's macros; no
# file of this project uses __DATE__ or __TIME__); without it, it would compile every PCH user uncached.
find_program(SKILL_CCACHE ccache)
if(SKILL_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros ${SKILL_CCACHE})
endif()

option(SKILL_WERROR "Treat warnings as errors (on in CI)" OFF)
option(SKILL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SKILL_BUILD_TESTS "Build the Catch2 tests" ON)
option(SKILL_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(SKILL_FUZZ "Build only the libraries and the libFuzzer targets of tests/fuzz (clang; scripts/fuzz)" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SkillWarnings)
include(SkillPch)
include(SkillDependencies)
include(SkillLibrary)

add_subdirectory(lib/common)
add_subdirectory(lib/dmp)
add_subdirectory(lib/bt)
add_subdirectory(lib/bls)
add_subdirectory(lib/sim)
add_subdirectory(lib/tasks)
if(SKILL_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(harness)

if(SKILL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SKILL_BUILD_BENCH)
  add_subdirectory(tests/bench)
endif()

include(SkillInstall)
