# Runs `CMD scene check SCENE` and prints its stderr and exit code for PASS_REGULAR_EXPRESSION.
execute_process(COMMAND ${CMD} scene check ${SCENE} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
message("${err}exit=${rc}")
