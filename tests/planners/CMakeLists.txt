corvid_add_test(test_planners
  SOURCES test_search_task.cpp test_heuristics.cpp test_searches.cpp test_planner_specs.cpp
  LIBS corvid_planners corvid_common)
