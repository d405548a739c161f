#!/bin/bash
# Regenerates p4_throw.trajectory.json, a real trajectory written by corvid: RSS'18 puzzle 4
# solved along the fixed skeleton (grasp gripperL blueBall) (throw gripperL blueBall)
# (sit blueBall bucket) -- the two-arm robot's links, table, bucket, stick and the ball's
# free flight. The file is corvid's output re-written without indentation (same numbers).
#   tests/viewer/make_real_fixture.sh [CORVID]      (default: the newest build*/bin/corvid)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
corvid=${1:-$(ls -t "$root"/build*/bin/corvid | head -1)}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$corvid" solve "$root/problems/rss18/p4" --out "$out" \
  --skeleton "(grasp gripperL blueBall) (throw gripperL blueBall) (sit blueBall bucket)" >/dev/null
"$corvid" verify "$out/solution-1/trajectory.json" >/dev/null
/usr/bin/python3 - "$out/solution-1/trajectory.json" "$here/p4_throw.trajectory.json" <<'PY'
import json, sys
with open(sys.argv[1]) as f:
    doc = json.load(f)
with open(sys.argv[2], "w") as f:
    json.dump(doc, f, separators=(",", ":"), sort_keys=True)
    f.write("\n")
PY
echo "wrote $here/p4_throw.trajectory.json"
