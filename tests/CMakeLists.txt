find_package(Catch2 2 REQUIRED)
include(Catch)

# One Catch2 main for every test binary, compiled once.
add_library(skill_catch_main STATIC catch_main.cpp)
target_link_libraries(skill_catch_main PUBLIC Catch2::Catch2)

# skill_add_test_dir(<dir> LIBS <targets>...): every tests/<dir>/*.cpp becomes part of test_<dir>;
# every TEST_CASE is its own ctest test.
function(skill_add_test_dir dir)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${dir} ${sources})
  target_link_libraries(test_${dir} PRIVATE skill_catch_main ${ARG_LIBS})
  target_include_directories(test_${dir} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Tests find worlds/, experiments/ and test data through these, never through the working directory.
  target_compile_definitions(test_${dir} PRIVATE
    SKILL_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SKILL_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SKILL_HARNESS_EXE="$<TARGET_FILE:harness>")
  skill_set_warnings(test_${dir})
  catch_discover_tests(test_${dir} TEST_PREFIX "${dir}: " PROPERTIES LABELS ${dir})
endfunction()

skill_add_test_dir(common LIBS skill::common)
skill_add_test_dir(dmp LIBS skill::dmp)
skill_add_test_dir(bt LIBS skill::bt)
skill_add_test_dir(bls LIBS skill::bls)
skill_add_test_dir(sim LIBS skill::sim)
skill_add_test_dir(tasks LIBS skill::tasks)
skill_add_test_dir(harness LIBS harness_cli)
if(TARGET test_harness)
  add_dependencies(test_harness harness)
endif()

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
