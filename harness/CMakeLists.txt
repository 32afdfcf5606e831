# The `harness` CLI. Everything but main() lives in harness_cli so tests can drive the commands in-process.
file(GLOB_RECURSE harness_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/commands/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

# The git description is baked in at build time (not configure time), so a rebuild after a commit is honest.
set(version_cpp ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(harness_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${version_cpp}
          -DFALLBACK=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/WriteVersion.cmake
  BYPRODUCTS ${version_cpp}
  COMMENT "Recording git description")

add_library(harness_cli STATIC ${harness_sources} ${version_cpp})
add_dependencies(harness_cli harness_version)
# Rewritten after every commit: keep it a one-line compile, without the precompiled header.
set_source_files_properties(${version_cpp} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_include_directories(harness_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(harness_cli PUBLIC skill::common skill::tasks CLI11::CLI11)
# PIC like the libraries, so it can reuse their precompiled header.
set_target_properties(harness_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
skill_set_warnings(harness_cli)
skill_use_pch(harness_cli LIBRARY)

add_executable(harness main.cpp)
target_link_libraries(harness PRIVATE harness_cli)
skill_set_warnings(harness)
