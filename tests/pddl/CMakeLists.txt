corvid_add_test(test_pddl
  SOURCES test_parser.cpp test_malformed.cpp
  LIBS corvid_pddl)
