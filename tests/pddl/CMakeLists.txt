corvid_add_test(test_pddl
  SOURCES test_parser.cpp test_malformed.cpp test_ground.cpp test_validate.cpp test_cross_check.cpp
  LIBS corvid_pddl)

# `corvid validate` end to end: messages and exit codes of the shared table.
add_test(NAME pddl.validate_cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_validate_cli.sh $<TARGET_FILE:corvid>
          ${CORVID_SHARED_DIR}/pddl/ipc-sample)
