# Used by the ctest entry bench.cli (corvid bench ... --list); the shared folder lies beside
# the repository.
name: cli
problems:
  - classical: ../../../../shared/pddl/ipc-sample
    domains: [gripper]
    limit: 1
planners:
  - name: default
