#!/usr/bin/env bash
# End-to-end check of `corvid validate`: messages and the shared exit codes
# (0 valid, 1 invalid plan, 3 malformed input, 2 usage).
# Usage: test_validate_cli.sh CORVID_BINARY IPC_SAMPLE_DIR
set -u
corvid=$1
blocks=$2/blocks
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
expect() {  # expect CODE NEEDLE -- command...
  local want=$1 needle=$2
  shift 3
  local out code
  out=$("$@" 2>&1)
  code=$?
  if [ "$code" -ne "$want" ]; then
    echo "FAIL: exit $code, wanted $want: $*"; echo "$out"; fail=1
  elif ! grep -qF -- "$needle" <<<"$out"; then
    echo "FAIL: output lacks '$needle': $*"; echo "$out"; fail=1
  else
    echo "ok: $want '$needle'"
  fi
}
# BLOCKS-4-0: goal (on d c) (on c b) (on b a), all four on the table.
cat > "$tmp/good.plan" <<'P'
(pick-up b)
(stack b a)
(pick-up c)
(stack c b)
(pick-up d)
(stack d c)
; cost = 6 (unit cost)
P
cat > "$tmp/bad-pre.plan" <<'P'
(pick-up b)
(stack b a)
(pick-up d)
(stack d c)
(pick-up c)
P
cat > "$tmp/short.plan" <<'P'
(pick-up b)
(stack b a)
P
printf '(pick-up b\n' > "$tmp/malformed.plan"
printf '(define (domain blocks)\n  (:predicates (on ?x ?y)\n' > "$tmp/broken-domain.pddl"

p=$blocks/probBLOCKS-4-0.pddl
expect 0 "Plan valid, cost 6" -- "$corvid" validate "$blocks/domain.pddl" "$p" "$tmp/good.plan"
expect 1 "unsatisfied precondition (clear c)" -- "$corvid" validate "$blocks/domain.pddl" "$p" "$tmp/bad-pre.plan"
expect 1 "Goal not satisfied" -- "$corvid" validate "$blocks/domain.pddl" "$p" "$tmp/short.plan"
expect 3 "broken-domain.pddl:2:3: error: unbalanced parentheses" -- "$corvid" validate "$tmp/broken-domain.pddl" "$p" "$tmp/good.plan"
expect 2 "missing argument" -- "$corvid" validate "$blocks/domain.pddl" "$p"
code=0; "$corvid" validate "$blocks/domain.pddl" "$p" "$tmp/malformed.plan" >/dev/null 2>&1 || code=$?
if [ "$code" -eq 0 ]; then echo "FAIL: a malformed plan file was accepted"; fail=1; else echo "ok: malformed plan rejected ($code)"; fi
exit $fail
