# The built-in default against an external planner (the npm STRIPS planner through
# scripts/strips-planner; any `--planner external:...` spec works the same way).
#   corvid bench suites/external.yaml
name: external
time_limit: 60
memory_limit: 2048
seeds: [1]
reference_costs: ../../shared/pddl/ipc-sample/optimal-costs.csv
problems:
  - classical: ../../shared/pddl/ipc-sample
    domains: [gripper, blocks]
    limit: 2
planners:
  - name: default
  - name: strips-npm
    options: [--planner, "external:strips"]
