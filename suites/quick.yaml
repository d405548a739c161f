# A one-minute smoke suite: small tasks of three IPC domains, two configurations, two seeds.
#   corvid bench suites/quick.yaml
name: quick
time_limit: 10
memory_limit: 1024
seeds: [1, 2]
reference_costs: ../../shared/pddl/ipc-sample/optimal-costs.csv
problems:
  - classical: ../../shared/pddl/ipc-sample
    domains: [gripper, blocks, miconic]
    limit: 3
planners:
  - name: default
  - name: lazy-gbfs-hadd
    options: [--planner, "lazy-gbfs(hadd)"]
