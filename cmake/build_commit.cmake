# Writes OUT, a header defining LSNAV_BUILD_COMMIT: the commit the sources are at, with
# "-dirty" when they have uncommitted changes, or "unknown" outside a git checkout (a
# Docker build context without .git). Rewritten only when it changes, so a build after a
# commit recompiles one file.
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=40
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR commit STREQUAL "")
  set(commit "unknown")
endif()
set(content "#pragma once\n#define LSNAV_BUILD_COMMIT \"${commit}\"\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL content)
  file(WRITE "${OUT}" "${content}")
endif()
