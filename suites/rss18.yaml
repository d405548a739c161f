# The six RSS'18 puzzles (problems/rss18, shared/puzzles/rss18.md) with the multi-bound tree
# search, two seeds, 60 s each: time to the first solution, solutions within the limit, best
# cost, bound statistics (Figs. 4 and 5), every solution checked by `corvid verify` and shown
# in a 3D gallery. 12 runs; with 2 jobs about 7 minutes (most puzzles use the whole limit).
#   corvid bench suites/rss18.yaml
name: rss18
time_limit: 60
grace: 15          # bound solves in flight finish after the limit; give them time to report
memory_limit: 4096
seeds: [1, 2]
jobs: 2
problems:
  - lgp: ../problems/rss18
planners:
  - name: mbts
    kind: lgp
    options: [--solutions, 12, --threads, 1]   # one core per run: runs go in parallel
    verify: true                               # corvid verify on every solution
