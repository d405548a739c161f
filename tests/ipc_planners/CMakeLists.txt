if(TARGET corvid_external)
  corvid_add_test(test_external
    SOURCES test_plan_file.cpp test_failure_modes.cpp test_conformance.cpp test_skeleton_stream.cpp test_presets.cpp test_export_cli.cpp test_solve_cli.cpp
    LIBS corvid_external corvid_planners corvid_export corvid_pddl)
  # The conformance suite runs the corvid binary and the npm strips planner as processes.
  if(TARGET corvid)
    add_dependencies(test_external corvid)
  endif()
  if(TARGET corvid_strips_planner)
    add_dependencies(test_external corvid_strips_planner)
  endif()
endif()
