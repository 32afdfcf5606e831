find_package(Catch2 2 REQUIRED)

# Unity batches: a test file's own cost is small beside the headers it parses and the templates it
# instantiates, so compiling eight at a time roughly halves the tests' compile time (results/speed/README.md).
# A file's helpers in its anonymous namespace then share a scope with its batch's: name them apart, or move
# shared ones to the directory's support header. make sanitize builds them one by one (SKILL_UNITY_TESTS=OFF),
# so each test file must also compile on its own.
option(SKILL_UNITY_TESTS "Compile each test directory's files in batches (one translation unit per batch)" ON)
set(SKILL_UNITY_TESTS_BATCH 8 CACHE STRING "Test files per unity batch")
include(Catch)

# One Catch2 main for every test binary, compiled once. It is Catch's own runner: no optimisation needed,
# and at -O3 it was the single most expensive file of the build.
add_library(skill_catch_main STATIC catch_main.cpp)
target_link_libraries(skill_catch_main PUBLIC Catch2::Catch2)
target_compile_options(skill_catch_main PRIVATE -O0)
skill_set_warnings(skill_catch_main)

# What every test translation unit is compiled with (also the PCH owner below, whose flags must match).
function(skill_test_compile_settings target)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  skill_set_warnings(${target})
  # Test code is compiled at -O1, the libraries under test keep the build type's flags (-O3 in Release).
  # Measured: the test files' compile CPU fell by 23 %, the suite's run time did not change (it is spent in
  # the libraries). Not in Debug, where -O0 is wanted for the debugger.
  target_compile_options(${target} PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O1>)
endfunction()

# Tests find worlds/, experiments/ and the harness binary through support/paths.hpp, never through the working
# directory. Only this file is compiled with the tree's paths, so no other test object depends on them.
add_library(skill_test_paths STATIC support/paths.cpp)
target_include_directories(skill_test_paths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(skill_test_paths PRIVATE
  SKILL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SKILL_HARNESS_EXE="$<TARGET_FILE:harness>")
skill_set_warnings(skill_test_paths)

# Owner of the tests' precompiled header (Catch2, nlohmann/json, Eigen); see cmake/SkillPch.cmake.
if(SKILL_PCH)
  add_library(skill_test_pch OBJECT support/pch_owner.cpp)
  target_link_libraries(skill_test_pch PRIVATE Catch2::Catch2 skill::common)
  skill_test_compile_settings(skill_test_pch)
  skill_use_pch(skill_test_pch TEST)
endif()

# skill_add_test_dir(<dir> LIBS <targets>...): every tests/<dir>/*.cpp becomes part of test_<dir>;
# every TEST_CASE is its own ctest test.
function(skill_add_test_dir dir)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${dir} ${sources})
  target_link_libraries(test_${dir} PRIVATE skill_catch_main skill_test_paths ${ARG_LIBS})
  skill_test_compile_settings(test_${dir})
  skill_use_pch(test_${dir} TEST)
  if(SKILL_UNITY_TESTS)
    set_target_properties(test_${dir} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${SKILL_UNITY_TESTS_BATCH})
  endif()
  catch_discover_tests(test_${dir} TEST_PREFIX "${dir}: " PROPERTIES LABELS ${dir})
endfunction()

skill_add_test_dir(common LIBS skill::common ZLIB::ZLIB)
skill_add_test_dir(dmp LIBS skill::dmp)
skill_add_test_dir(bt LIBS skill::bt)
skill_add_test_dir(bls LIBS skill::bls)
skill_add_test_dir(sim LIBS skill::sim)
skill_add_test_dir(tasks LIBS skill::tasks)
skill_add_test_dir(harness LIBS harness_cli)
# Every robot description passes urdfdom's own checker (check_urdf, liburdfdom-tools).
file(GLOB robot_urdfs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/worlds/robots/*.urdf
     ${PROJECT_SOURCE_DIR}/worlds/robots/*/urdf/*.urdf)
foreach(urdf IN LISTS robot_urdfs)
  get_filename_component(robot ${urdf} NAME_WE)
  add_test(NAME "robots: check_urdf ${robot}" COMMAND ${SKILL_CHECK_URDF} ${urdf})
  set_tests_properties("robots: check_urdf ${robot}" PROPERTIES LABELS robots FAIL_REGULAR_EXPRESSION "[Ee]rror"
                       PASS_REGULAR_EXPRESSION "Successfully Parsed XML")
endforeach()
# The committed robot-description package is its generator's output, byte for byte.
add_test(NAME "robots: ur5_mesh_description is what scripts/make-mesh-arm writes"
  COMMAND bash -c "command -v python3 >/dev/null || exit 77; out=$(mktemp -d) && python3 '${PROJECT_SOURCE_DIR}/scripts/make-mesh-arm' \"$out\" >/dev/null && diff -r \"$out\" '${PROJECT_SOURCE_DIR}/worlds/robots/ur5_mesh_description'; rc=$?; rm -rf \"$out\"; exit $rc")
set_tests_properties("robots: ur5_mesh_description is what scripts/make-mesh-arm writes" PROPERTIES LABELS robots SKIP_RETURN_CODE 77)
if(TARGET test_harness)
  add_dependencies(test_harness harness)
endif()
# Bad input as a user gives it, through the harness binary: every case of issue 20 as a regression test.
skill_add_test_dir(robustness LIBS harness_cli)
if(TARGET test_robustness)
  add_dependencies(test_robustness harness)
endif()

# Committed results cannot go stale: the fast ones (the three wiping experiments, one peg-ring seed) are re-run
# from their recorded commands and their summary.json compared byte for byte. When a change alters them:
# scripts/regenerate-results --fast (about a minute), and commit the folders.
add_test(NAME "results: fast results are not stale"
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/regenerate-results --check --fast --harness $<TARGET_FILE:harness>)
set_tests_properties("results: fast results are not stale" PROPERTIES LABELS results TIMEOUT 900)
# Committed folders keep their logs as runs/*.jsonl.gz: plotting from them equals plotting from plain logs.
add_test(NAME "results: compressed run logs read as plain ones"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/results/compressed_logs_test.sh $<TARGET_FILE:harness> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/compressed_logs)
set_tests_properties("results: compressed run logs read as plain ones" PROPERTIES LABELS results)
# The READMEs' result tables are written from the committed results by scripts/readme-tables.
add_test(NAME "results: the READMEs' tables are the committed results'"
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/readme-tables --check --harness $<TARGET_FILE:harness>)
set_tests_properties("results: the READMEs' tables are the committed results'" PROPERTIES LABELS results)
add_test(NAME "results: a merged README table prints each folder's cells as harness table does"
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/results/merged_table_test.py $<TARGET_FILE:harness> ${PROJECT_SOURCE_DIR})
set_tests_properties("results: a merged README table prints each folder's cells as harness table does" PROPERTIES LABELS results)

# The replay page of `harness view` in Debian's headless Chromium (skipped, exit 77, without a browser).
add_test(NAME "viewer: only viewer/src/tasks/*.js knows a task"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/generic_parts_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties("viewer: only viewer/src/tasks/*.js knows a task" PROPERTIES LABELS viewer)
add_test(NAME "viewer: replay page in headless Chromium (bodies, peg pose, tree statuses, screenshot)"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/run_browser_test.sh $<TARGET_FILE:harness> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/viewer)
set_tests_properties("viewer: replay page in headless Chromium (bodies, peg pose, tree statuses, screenshot)"
  PROPERTIES SKIP_RETURN_CODE 77 LABELS viewer TIMEOUT 300)
add_test(NAME "viewer: the URDF arm's links drawn at their recorded poses in headless Chromium"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/run_browser_test.sh $<TARGET_FILE:harness> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/viewer_arm arm)
set_tests_properties("viewer: the URDF arm's links drawn at their recorded poses in headless Chromium"
  PROPERTIES SKIP_RETURN_CODE 77 LABELS viewer TIMEOUT 300)
add_test(NAME "viewer: the mesh arm's hulls drawn at their recorded poses in headless Chromium"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/run_browser_test.sh $<TARGET_FILE:harness> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/viewer_mesh_arm mesh_arm)
set_tests_properties("viewer: the mesh arm's hulls drawn at their recorded poses in headless Chromium"
  PROPERTIES SKIP_RETURN_CODE 77 LABELS viewer TIMEOUT 300)
add_test(NAME "viewer: a recorded wiping run (parts, pad, tree) in headless Chromium"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/viewer/run_browser_test.sh $<TARGET_FILE:harness> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/viewer_wiping wiping)
set_tests_properties("viewer: a recorded wiping run (parts, pad, tree) in headless Chromium"
  PROPERTIES SKIP_RETURN_CODE 77 LABELS viewer TIMEOUT 300)

# Install/export rules: another CMake project can find_package(skill_harness) and link skill::<lib>.
set(consumer_link_flags "")
if(SKILL_SANITIZE)
  set(consumer_link_flags "-fsanitize=address,undefined")
endif()
add_test(NAME "foundation: installed libraries work through find_package"
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/consumer-scratch "-DLINK_FLAGS=${consumer_link_flags}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check.cmake)
set_tests_properties("foundation: installed libraries work through find_package" PROPERTIES LABELS foundation)

# The project's files cite only the project's own documents (docs/architecture.md and the READMEs).
add_test(NAME "foundation: no file cites a document outside the repository"
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/standalone/check.cmake)
set_tests_properties("foundation: no file cites a document outside the repository" PROPERTIES LABELS foundation)
