# The harness tests (Python unittest, Debian's python3 with python3-yaml and
# python3-matplotlib), one ctest entry per test group so that ctest -j spreads them.
find_program(CORVID_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CORVID_DEBIAN_PYTHON)
  message(WARNING "tests/bench: /usr/bin/python3 not found; harness tests skipped")
  return()
endif()
foreach(t ExitCodeTable SuiteFile Parsers Scores ProgressEstimate
          Runs.test_parallel_runs_limits_and_statuses
          Runs.test_one_job_at_a_time Runs.test_resume_after_interrupt
          Runs.test_resume_after_sigkill_kills_leftover_runs Runs.test_ompl_log
          Runs.test_slurm_array Runs.test_plots Runs.test_report_links_the_plots_and_views)
  add_test(NAME bench.${t}
           COMMAND ${CORVID_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_bench.py ${t})
  set_tests_properties(bench.${t} PROPERTIES TIMEOUT 120
                       ENVIRONMENT "CORVID_SHARED_DIR=${CORVID_SHARED_DIR}")
endforeach()

# scripts/solve-traces.py: the early-stop replay of `corvid solve --trace-levels` results.
add_test(NAME bench.solve_traces
         COMMAND ${CORVID_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_solve_traces.py)
set_tests_properties(bench.solve_traces PROPERTIES TIMEOUT 60)

# `corvid bench` hands over to the harness.
if(TARGET corvid)
  add_test(NAME bench.cli
           COMMAND corvid bench ${CMAKE_CURRENT_SOURCE_DIR}/data/cli-suite.yaml --list
                   --out ${CMAKE_CURRENT_BINARY_DIR}/cli-results)
  set_tests_properties(bench.cli PROPERTIES TIMEOUT 60
                       PASS_REGULAR_EXPRESSION "^0 default\\.gripper\\.prob01\\.s0 pending")
endif()

# `corvid bench` on a real LGP solution: RSS'18 p4 along a fixed skeleton (a few seconds)
# next to a classical task, through the C++ entry point.
if(TARGET corvid AND EXISTS ${CORVID_SOURCE_DIR}/problems/rss18/p4/problem.pddl)
  add_test(NAME bench.real_lgp
           COMMAND ${CMAKE_COMMAND} -E env CORVID=$<TARGET_FILE:corvid>
                   CORVID_SHARED_DIR=${CORVID_SHARED_DIR}
                   ${CORVID_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_real_lgp.py)
  set_tests_properties(bench.real_lgp PROPERTIES TIMEOUT 300)
endif()

# scripts/bench-skeletons.py on two real skeletons of RSS'18 p4.
if(TARGET corvid AND EXISTS ${CORVID_SOURCE_DIR}/problems/rss18/p4/problem.pddl)
  add_test(NAME bench.skeletons
           COMMAND ${CMAKE_COMMAND} -E env CORVID=$<TARGET_FILE:corvid>
                   ${CORVID_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_bench_skeletons.py)
  set_tests_properties(bench.skeletons PROPERTIES TIMEOUT 300)
endif()

# A suite as a Slurm job array on a private single-node cluster (skipped, exit 77, when the
# Slurm daemons are not installed or cannot start here).
find_program(CORVID_SLURMCTLD slurmctld PATHS /usr/sbin)
if(CORVID_SLURMCTLD)
  add_test(NAME bench.slurm_cluster COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_cluster.sh)
  set_tests_properties(bench.slurm_cluster PROPERTIES TIMEOUT 240 SKIP_RETURN_CODE 77)
endif()
