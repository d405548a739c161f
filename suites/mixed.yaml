# Classical IPC tasks and the RSS'18 puzzles corvid solves (p4: hit/throw the ball into the
# bucket, p1: the ball out of reach) in one suite: two classical and two LGP planner
# configurations, two seeds. 32 classical runs of a second or less and 8 LGP runs of up to
# 60 s; with 2 jobs about 5 minutes (docs/bench.md has the measured numbers).
#   corvid bench suites/mixed.yaml
name: mixed
time_limit: 60
grace: 15          # bound solves in flight finish after the limit; give them time to report
memory_limit: 3072
seeds: [1, 2]
jobs: 2
reference_costs: ../../shared/pddl/ipc-sample/optimal-costs.csv
problems:
  - classical: ../../shared/pddl/ipc-sample
    domains: [gripper, blocks, miconic, logistics00]
    limit: 2
  - lgp: ../problems/rss18
    problems: [p1, p4]
planners:
  - name: default
  - name: lazy-gbfs-hadd
    options: [--planner, "lazy-gbfs(hadd)"]
  - name: mbts
    kind: lgp
    options: [--threads, 1]                        # one core per run: runs go in parallel
    verify: true                                   # corvid verify on every solution
  - name: mbts-coarse
    kind: lgp
    options: [--threads, 1, --steps-per-phase, 10]  # half the P3 slices per action phase
    verify: true
