# Writes OUTPUT with the git description of SOURCE_DIR; rewrites it only when it changed.
# "-dirty" when a tracked file outside results/ differs from the commit: regenerating committed results
# rewrites results/ with this very binary, and that must not make the binary's own description dirty.
execute_process(COMMAND git describe --always --tags
  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE desc OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE rc ERROR_QUIET)
if(NOT rc EQUAL 0 OR desc STREQUAL "")
  set(desc "${FALLBACK}-unknown")
else()
  execute_process(COMMAND git status --porcelain --untracked-files=no -- . ":(exclude)results"
    WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE changes OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT changes STREQUAL "")
    set(desc "${desc}-dirty")
  endif()
endif()
set(content "namespace harness { const char* gitDescription() { return \"${desc}\"; } }\n")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
else()
  set(old "")
endif()
if(NOT old STREQUAL content)
  file(WRITE ${OUTPUT} "${content}")
endif()
