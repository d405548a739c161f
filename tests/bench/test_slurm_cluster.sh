#!/bin/bash
# A suite run as a Slurm job array on a private single-node cluster
# (scripts/bench/slurm-single-node.sh): every array task writes its record, the report step
# runs after them (afterany dependency) and gathers all of them. Exit 77 (skipped) when no
# cluster can be started here.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=$(mktemp -d /tmp/corvid-slurm-test-XXXXXX)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/dom"
echo "(define (domain fake))" > "$work/dom/domain.pddl"
printf ';; fake: cost 4\n' > "$work/dom/a.pddl"
printf ';; fake: cost-plus-seed 5\n' > "$work/dom/b.pddl"
printf ';; fake: exit 10\n' > "$work/dom/c.pddl"
cat > "$work/suite.yaml" <<YAML
name: cluster
corvid: $here/fake_corvid.sh
time_limit: 20
memory_limit: 200
seeds: [1, 2]
out: out
problems:
  - classical: dom
planners:
  - name: plain
YAML
/usr/bin/python3 "$root/scripts/corvid-bench" "$work/suite.yaml" --slurm
check() {
  bash "$work/out/slurm/submit.sh"
  for _ in $(seq 1 600); do
    [ -z "$(squeue -h 2>/dev/null)" ] && break
    sleep 0.2
  done
  [ -z "$(squeue -h)" ] || { echo "jobs still queued:"; squeue; return 1; }
  records=$(ls "$work/out/runs" | wc -l)
  [ "$records" = 6 ] || { echo "expected 6 records, got $records"; return 1; }
  [ "$(ls "$work/out/slurm/logs" | grep -c '^[0-9]*_[0-9]*\.out$')" = 6 ] ||
    { echo "expected one log per array task"; ls "$work/out/slurm/logs"; return 1; }
  [ "$(tail -n +2 "$work/out/results.csv" | wc -l)" = 6 ] || { echo "results.csv incomplete"; return 1; }
  grep -q "| plain | 6 | 4 | 0 | 2 / 3 |" "$work/out/report.md" ||
    { echo "unexpected report:"; cat "$work/out/report.md"; return 1; }
  grep -q '"status": "unsolvable"' "$work/out/runs/plain.dom.c.s2.json"
  echo "slurm array: 6 tasks, 6 records, report gathered"
}
export -f check
export work
"$root/scripts/bench/slurm-single-node.sh" "$work/cluster" bash -c check
