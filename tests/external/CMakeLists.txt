if(TARGET corvid_external)
  corvid_add_test(test_external
    SOURCES test_plan_file.cpp test_failure_modes.cpp
    LIBS corvid_external corvid_planners corvid_export corvid_pddl)
endif()
