# Runs `npm ci` for the strips planner wrapper; a failure (e.g. no registry) is a warning,
# not a build error: the strips tests then skip, saying that the package is missing.
execute_process(COMMAND ${NPM} ci --prefix ${DIR} --no-audit --no-fund --prefer-offline --loglevel=error
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(WARNING "npm ci in ${DIR} failed (${rc}): the strips planner is not installed")
endif()
