# Google Benchmark binaries, one per library: tests/bench/bench_<lib>.cpp -> bench_<lib>.
# Not part of `all`, so `make test` does not pay for them: `make bench` builds and runs them, and .ci/run
# builds them (target `benchmarks`) after the tests so that they cannot rot.
find_package(benchmark REQUIRED)
foreach(lib IN ITEMS dmp bt bls sim tasks)
  set(src ${CMAKE_CURRENT_SOURCE_DIR}/bench_${lib}.cpp)
  if(EXISTS ${src})
    # tests/support/paths.cpp: the benchmarks share the sim tests' helpers, which find the tree through it.
    add_executable(bench_${lib} EXCLUDE_FROM_ALL ${src} ${PROJECT_SOURCE_DIR}/tests/support/paths.cpp)
    target_link_libraries(bench_${lib} PRIVATE skill::${lib} benchmark::benchmark_main)
    target_include_directories(bench_${lib} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
    target_compile_definitions(bench_${lib} PRIVATE SKILL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                               SKILL_HARNESS_EXE="$<TARGET_FILE:harness>")
    skill_set_warnings(bench_${lib})
    list(APPEND bench_targets bench_${lib})
  endif()
endforeach()
# MuJoCo beside lib/sim on a like scene (bench_sim_mujoco.cpp): only where MuJoCo is installed (an optional
# development package, Debian's libmujoco-dev; scripts/install-deps --with-mujoco).
find_package(mujoco QUIET)
# Debian's package config names /usr/include/libqhull_r, which only libqhull-dev provides: without it the
# imported target cannot be used, so the comparison is skipped rather than the configure failing.
set(mujoco_usable ${mujoco_FOUND})
if(mujoco_FOUND)
  get_target_property(mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  foreach(dir IN LISTS mujoco_includes)
    if(NOT EXISTS "${dir}")
      message(STATUS "bench_sim_mujoco skipped: MuJoCo's CMake package names ${dir}, which is missing "
                     "(scripts/install-deps --with-mujoco installs it)")
      set(mujoco_usable FALSE)
    endif()
  endforeach()
endif()
if(mujoco_usable)
  add_executable(bench_sim_mujoco EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/bench_sim_mujoco.cpp)
  target_link_libraries(bench_sim_mujoco PRIVATE skill::sim mujoco::mujoco benchmark::benchmark_main)
  target_compile_definitions(bench_sim_mujoco PRIVATE SKILL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  skill_set_warnings(bench_sim_mujoco)
  list(APPEND bench_targets bench_sim_mujoco)
endif()
add_custom_target(benchmarks DEPENDS ${bench_targets})
