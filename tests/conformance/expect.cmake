# cmake -DCOMMAND=<cmd;args> -DEXPECT_CODE=N -DEXPECT_REGEX=RE -P expect.cmake
# Runs COMMAND; fails unless it exits with EXPECT_CODE and its output
# (stdout and stderr) matches EXPECT_REGEX.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT code STREQUAL "${EXPECT_CODE}")
  message(FATAL_ERROR "exit code ${code}, expected ${EXPECT_CODE}")
endif()
if(NOT "${out}${err}" MATCHES "${EXPECT_REGEX}")
  message(FATAL_ERROR "output does not match: ${EXPECT_REGEX}")
endif()
