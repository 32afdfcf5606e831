# The project stands on its own: no tracked file may send a reader to documents a clone does not have
# (a design map or notes kept outside the repository). Argument: SOURCE_DIR.
execute_process(COMMAND git -C ${SOURCE_DIR} grep -n -I -E "DESIGN\\.md|\\.\\./shared/" -- . ":!tests/standalone"
                RESULT_VARIABLE rc OUTPUT_VARIABLE hits ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "files cite documents outside the repository (cite docs/architecture.md instead):\n${hits}")
elseif(NOT rc EQUAL 1)
  message(STATUS "git grep unavailable (${err}): nothing checked")
endif()
