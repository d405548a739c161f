corvid_add_test(test_planners
  SOURCES test_search_task.cpp test_heuristics.cpp test_searches.cpp test_planner_specs.cpp
  LIBS corvid_planners corvid_common)

if(TARGET corvid_pddl)
  corvid_add_test(test_planners_ipc
    SOURCES test_ipc_sample.cpp
    LIBS corvid_planners corvid_pddl corvid_common)
  corvid_add_test(test_plan_command
    SOURCES test_plan_command.cpp
    LIBS corvid_pddl corvid_common)
  add_dependencies(test_plan_command corvid)
  if(CORVID_BUILD_BENCHMARKS)
    find_package(benchmark QUIET)
    if(benchmark_FOUND)
      add_executable(bench_planners bench_planners.cpp)
      target_link_libraries(bench_planners PRIVATE corvid_planners corvid_pddl benchmark::benchmark)
      target_compile_definitions(bench_planners PRIVATE CORVID_SHARED_DIR="${CORVID_SHARED_DIR}")
    endif()
  endif()
endif()
