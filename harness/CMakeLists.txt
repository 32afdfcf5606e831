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

# The replay page of `harness view`: viewer/ bundled by node (esbuild) from the npm packages that
# scripts/install-deps installs from viewer/package-lock.json.
set(viewer_dir ${PROJECT_SOURCE_DIR}/viewer)
set(viewer_cpp ${CMAKE_CURRENT_BINARY_DIR}/viewer_page.cpp)
file(GLOB_RECURSE viewer_sources CONFIGURE_DEPENDS ${viewer_dir}/src/*)
find_program(SKILL_NODE node)
if(NOT SKILL_NODE)
  message(FATAL_ERROR "node not found: scripts/install-deps installs it (the viewer page is built with node)")
endif()
add_custom_command(OUTPUT ${viewer_cpp}
  COMMAND ${SKILL_NODE} ${viewer_dir}/build.mjs ${viewer_cpp}
  DEPENDS ${viewer_sources} ${viewer_dir}/build.mjs ${viewer_dir}/package-lock.json
  COMMENT "Bundling the viewer page (three, uPlot, viewer/src)"
  VERBATIM)
set_source_files_properties(${viewer_cpp} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)

add_library(harness_cli STATIC ${harness_sources} ${version_cpp} ${viewer_cpp})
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
