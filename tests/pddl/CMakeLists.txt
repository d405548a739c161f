corvid_add_test(test_pddl
  SOURCES test_parser.cpp test_malformed.cpp test_ground.cpp test_validate.cpp test_cross_check.cpp
  LIBS corvid_pddl)
