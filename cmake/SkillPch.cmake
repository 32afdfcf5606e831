# Precompiled headers. Nearly every translation unit includes nlohmann/json and Eigen (through
# common/json_file.hpp), and every test Catch2; parsing them once per build instead of once per file is
# what a PCH buys. It does not buy more: the template code those headers instantiate is still compiled
# per file (see the README's build-time figures).
#
# Two PCHs in all, so the build compiles each header set once:
#   skill_common owns the library one; sim, tasks and harness_cli reuse it (same flags: all PIC);
#   skill_test_pch (tests/CMakeLists.txt) owns the test one; every test binary reuses it.
# dmp, bt and bls do not use it: most of their files include neither header, and loading the 150 MB PCH
# costs ~1 s per file — measured, their build got 15-30 % slower with it.
# GCC refuses a PCH built with other code-generation flags; CMake passes -Winvalid-pch, so with
# SKILL_WERROR a mismatch is a build error rather than a silent slowdown.
#
# The PCH is force-included, so a file that forgets one of these includes still compiles here. Configure
# with -DSKILL_PCH=OFF to check a change for that (make sanitize does: its tree builds without PCH).
option(SKILL_PCH "Precompile the third-party headers most files include" ON)

set(SKILL_PCH_LIBRARIES common sim tasks)  # skill_add_library names that take the library PCH
set(SKILL_PCH_LIBRARY_HEADERS <nlohmann/json.hpp> <Eigen/Core> <Eigen/Geometry> <map> <memory> <string> <vector>)
set(SKILL_PCH_TEST_HEADERS <catch2/catch.hpp> ${SKILL_PCH_LIBRARY_HEADERS})

# skill_use_pch(<target> LIBRARY|TEST): give <target> the PCH of its kind.
function(skill_use_pch target kind)
  if(NOT SKILL_PCH)
    return()
  endif()
  if(kind STREQUAL "LIBRARY")
    set(owner skill_common)
    set(headers ${SKILL_PCH_LIBRARY_HEADERS})
  elseif(kind STREQUAL "TEST")
    set(owner skill_test_pch)
    set(headers ${SKILL_PCH_TEST_HEADERS})
  else()
    message(FATAL_ERROR "skill_use_pch: kind must be LIBRARY or TEST, got '${kind}'")
  endif()
  if(target STREQUAL owner)
    target_precompile_headers(${target} PRIVATE ${headers})
  else()
    target_precompile_headers(${target} REUSE_FROM ${owner})
  endif()
endfunction()
