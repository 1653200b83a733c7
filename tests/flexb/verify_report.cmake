# CTest fixture "verify_report" (tests/flexb/CMakeLists.txt): the whole verification catalogue,
# evaluated once per test run by the real binary — `flexb verify --json --short --report <DIR>`: the
# catalogue and the hard-case suite in its short forms (R-HARD-1) — with its JSON in <DIR>.json,
# its exit status in <DIR>.status and its standard error in <DIR>.err. The catalogue takes
# minutes under ASan, the hard cases' short forms seconds; FlexbCommand.VerifyWritesTheReport (the CLI) and the
# documents test of NFR-TRACE-7 (every check's requirement and evidence) read what it wrote.
# Exit status 0 (no check fails) and 1 (a check fails) are results for those tests to judge;
# anything else (a crash, a sanitizer report) fails this test.
# Usage: cmake -DFLEXB_EXE=<flexb> -DDIR=<report dir> -P verify_report.cmake
file(REMOVE_RECURSE "${DIR}")
file(REMOVE "${DIR}.json" "${DIR}.status" "${DIR}.err")
execute_process(COMMAND "${FLEXB_EXE}" verify --json --short --report "${DIR}"
                OUTPUT_FILE "${DIR}.json" ERROR_FILE "${DIR}.err" RESULT_VARIABLE status)
file(READ "${DIR}.err" err)
message(STATUS "flexb verify --json --short --report ${DIR}: exit status ${status}\n${err}")
if(NOT status MATCHES "^[01]$")
  message(FATAL_ERROR "flexb verify failed (exit status ${status}):\n${err}")
endif()
file(WRITE "${DIR}.status" "${status}\n")
