#!/bin/sh
# A misbehaving IPC planner for corvid's adapter tests.
# usage: fake-planner.sh MODE PLAN PIDFILE [PLAN-TEXT]
#   sleep       never finishes (and keeps a background child alive)
#   segfault    dies of SIGSEGV            abort      dies of SIGABRT
#   no-plan     exits 0 without a plan     fail       exits 7 without a plan
#   malformed   writes an unparsable plan  write      writes PLAN-TEXT to PLAN and exits 0
#   anytime     writes PLAN-TEXT to PLAN.1, then PLAN.2 (same text), then never finishes
#   memory      allocates until the memory limit stops it
#   orphan      leaves a background child running and exits 0 without a plan
#   unsolvable  exits 10 (corvid's "proved unsolvable")
# Every process it starts appends its pid to PIDFILE, so tests can check none survives.
mode=$1
plan=$2
pids=$3
text=$4
echo $$ >> "$pids"
case "$mode" in
  sleep)
    sleep 1000 &
    echo $! >> "$pids"
    while :; do sleep 1; done ;;
  segfault) kill -SEGV $$ ;;
  abort) kill -ABRT $$ ;;
  no-plan) exit 0 ;;
  fail) echo "fake planner: giving up" >&2; exit 7 ;;
  malformed) printf '(pick-up a\n(stack a b)\n' > "$plan"; exit 0 ;;
  write) printf '%s\n' "$text" > "$plan"; exit 0 ;;
  anytime)
    printf '%s\n' "$text" > "$plan.1"
    printf '%s\n' "$text" > "$plan.2"
    while :; do sleep 1; done ;;
  memory)
    exec python3 -c '
import os, sys
with open(sys.argv[1], "a") as f: f.write("%d\n" % os.getpid())
chunks = []
while True:
    chunks.append(bytearray(16 * 1024 * 1024))
' "$pids" ;;
  orphan)
    sleep 1000 &
    echo $! >> "$pids"
    exit 0 ;;
  unsolvable) echo "fake planner: proved unsolvable" >&2; exit 10 ;;
  *) echo "fake-planner.sh: unknown mode $mode" >&2; exit 2 ;;
esac
