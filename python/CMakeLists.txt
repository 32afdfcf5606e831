# The Python module skill_harness: the package's .py files and the pybind11 extension _core, assembled in
# <build>/python/skill_harness (PYTHONPATH=<build>/python), and installed into Python's site-packages.
# Not in the sanitizer tree: an ASan-instrumented extension loads into python3 only with the ASan runtime preloaded,
# and the interpreter's own allocations would then drown the reports. The C++ side of the seam is tested there by
# tests/tasks/external_policy_test.cpp.
if(SKILL_SANITIZE)
  return()
endif()

# The Debian interpreter by default: the NumPy, scikit-learn, PyTorch and pytest that scripts/install-deps installs
# are its packages (another python3 first on PATH, a pyenv one say, would not find them).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(WARNING "pybind11 or Python 3 not found: the Python module is not built (scripts/install-deps installs them)")
  return()
endif()

set(package_dir ${CMAKE_BINARY_DIR}/python/skill_harness)
# NO_EXTRAS: no link-time optimization (the libraries are built without it) and no stripping.
pybind11_add_module(skill_harness_core MODULE NO_EXTRAS src/module.cpp src/python_model.cpp)
set_target_properties(skill_harness_core PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir}
                                                    CXX_VISIBILITY_PRESET hidden)
target_link_libraries(skill_harness_core PRIVATE harness_cli)
skill_set_warnings(skill_harness_core)

file(GLOB package_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/skill_harness/*.py)
set(package_copies)
foreach(source ${package_sources})
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${source} ${package_dir}/${name}
                     DEPENDS ${source} VERBATIM)
  list(APPEND package_copies ${package_dir}/${name})
endforeach()
add_custom_target(skill_harness_python ALL DEPENDS ${package_copies})
add_dependencies(skill_harness_core skill_harness_python)

# Relative to the install prefix (so `cmake --install --prefix P` honours P): where this interpreter looks under its
# prefix; Debian's scheme (posix_local) reads PREFIX/lib/python3.X/dist-packages.
if(NOT DEFINED SKILL_PYTHON_INSTALL_DIR)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c [=[
import sysconfig
scheme = sysconfig.get_default_scheme()
path = sysconfig.get_path("platlib", "posix_prefix" if scheme == "posix_local" else scheme, vars={"base": "@", "platbase": "@"})
print((path.replace("site-packages", "dist-packages") if scheme == "posix_local" else path)[2:])
]=] OUTPUT_VARIABLE SKILL_PYTHON_INSTALL_DIR OUTPUT_STRIP_TRAILING_WHITESPACE)
endif()
install(TARGETS skill_harness_core LIBRARY DESTINATION ${SKILL_PYTHON_INSTALL_DIR}/skill_harness)
install(FILES ${package_sources} DESTINATION ${SKILL_PYTHON_INSTALL_DIR}/skill_harness)

if(SKILL_BUILD_TESTS)
  # One ctest per test file, so `ctest -j` spreads them and a failure names its file.
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test ${python_tests})
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME python_${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(python_${name} PROPERTIES
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SKILL_HARNESS_BIN=$<TARGET_FILE:harness>"
                         TIMEOUT 300)
  endforeach()
endif()
