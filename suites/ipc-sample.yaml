# The IPC sample tasks against three built-in configurations, scored against the proven
# optimal costs. About 3 x 44 runs; with 2 jobs a few minutes.
#   corvid bench suites/ipc-sample.yaml
name: ipc-sample
time_limit: 30
memory_limit: 2048
seeds: [1]
reference_costs: ../../shared/pddl/ipc-sample/optimal-costs.csv
problems:
  - classical: ../../shared/pddl/ipc-sample
planners:
  - name: default
  - name: gbfs-ff-eager
    options: [--planner, "eager-gbfs(ff)"]
  - name: astar-lmcut
    options: [--search, astar, --heuristic, lmcut]
