#!/bin/bash
# A stand-in for the corvid executable in the harness tests. It reads what to do from
# `;; fake: WORD ARG` lines of the problem file (plan) or of DIR/fake.txt (solve):
#   sleep S | exit CODE | cost C | cost-plus-seed C | hog MIB | hang | solutions N |
#   rendezvous DIR N [POLLS] (wait until N runs have reached this line; exit 30 after
#   POLLS x 0.1 s, default 200)
# `plan` writes an IPC plan with `; cost = C`, prints statistics lines and exits with CODE
# (0 by default); `solve` writes OUT/summary.json with N solutions and bound evaluations.
set -u
if [ "${1:-}" = "--version" ]; then echo "corvid 9.9.9-fake"; exit 0; fi
cmd=$1; shift
if [ "$cmd" = verify ]; then grep -q '"bad"' "$1" && exit 1; exit 0; fi
if [ "$cmd" = view ]; then echo "<html>gallery of $1</html>" > "$3"; exit 0; fi
plan_file= out= seed=0 time_limit=
positional=()
while [ $# -gt 0 ]; do
  case "$1" in
    --plan-file) plan_file=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --time-limit) time_limit=$2; shift 2 ;;
    --memory-limit) shift 2 ;;
    --*) shift ;;
    *) positional+=("$1"); shift ;;
  esac
done
if [ "$cmd" = plan ]; then directives=${positional[1]}; else directives=${positional[0]}/fake.txt; fi
get() { sed -n "s/^;; fake: $1 //p" "$directives" | head -n 1; }
has() { grep -q "^;; fake: $1" "$directives"; }

[ -n "$(get sleep)" ] && sleep "$(get sleep)"
if [ -n "$(get rendezvous)" ]; then
  read -r dir count polls <<< "$(get rendezvous)"
  mkdir -p "$dir" && touch "$dir/$$"
  for _ in $(seq 1 "${polls:-200}"); do
    [ "$(ls "$dir" | wc -l)" -ge "$count" ] && break
    sleep 0.1
  done
  [ "$(ls "$dir" | wc -l)" -ge "$count" ] || exit 30
fi
if [ -n "$(get hog)" ]; then
  /usr/bin/python3 -c "
import time
b = bytearray($(get hog) << 20)
b[::4096] = b'x' * len(b[::4096])
time.sleep(30)"
fi
if has hang; then
  trap '' TERM
  sleep 30 &
  echo $! > child.pid
  wait
  sleep 30
fi
code=$(get exit); code=${code:-0}
cost=$(get cost)
[ -n "$(get cost-plus-seed)" ] && cost=$(( $(get cost-plus-seed) + seed ))
cost=${cost:-3}
if [ "$cmd" = plan ]; then
  echo "expanded: $((10 * cost))"
  echo "generated = $((25 * cost))"
  echo "search time: 0.01 s"
  if [ "$code" = 0 ]; then
    { for i in $(seq 1 "$cost"); do echo "(step s$i)"; done
      echo "; cost = $cost (general cost)"; } > "$plan_file"
  fi
  exit "$code"
fi
# solve: N solutions whose costs fall as they come, two bound evaluations per solution
n=$(get solutions); n=${n:-2}
mkdir -p "$out"
{
  echo '{"format": "corvid-summary/1", "settings": {"seed": '"$seed"'}, "solutions": ['
  for i in $(seq 1 "$n"); do
    [ "$i" -gt 1 ] && echo ","
    printf '{"time": %s, "cost": %s, "skeleton": [{"action": "grasp", "args": ["g%s"]}]}' \
      "0.$i" "$((cost * 10 - i))" "$i"
  done
  echo '], "evaluations": ['
  for i in $(seq 1 "$n"); do
    [ "$i" -gt 1 ] && echo ","
    printf '{"level": "P1", "skeleton": [{"action": "grasp", "args": ["g%s"]}], "feasible": true, "cost": 1, "seconds": 0.01},\n' "$i"
    printf '{"level": "P2", "skeleton": [{"action": "grasp", "args": ["g%s"]}], "feasible": true, "cost": %s, "seconds": 0.02},\n' "$i" "$((cost * 10 - i - 1))"
    printf '{"level": "P3", "skeleton": [{"action": "grasp", "args": ["g%s"], "slice": 1}, {"action": "place", "args": []}], "feasible": false, "cost": 9, "seconds": 0.5}' "$i"
  done
  echo ']}'
} > "$out/summary.json"
for i in $(seq 1 "$n"); do
  mkdir -p "$out/solution-$i"
  # the last solution fails `verify` when the directives say `bad-last`
  if has bad-last && [ "$i" = "$n" ]; then echo '{"tag": "bad"}'; else echo '{"tag": "good"}'; fi \
    > "$out/solution-$i/trajectory.json"
done
exit "$code"
