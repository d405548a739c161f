#!/usr/bin/env bash
# Fuzzes the PDDL front end (lexer, parser, checks, grounding, plan validation) with libFuzzer
# for a bounded time. Usage: scripts/fuzz-pddl.sh [SECONDS=60]
# Builds the target with clang (-fsanitize=fuzzer,address,undefined) in build-fuzz/ (or
# $CORVID_FUZZ_BUILD_DIR), seeds a temporary corpus with the IPC sample (domains, problems,
# and domain+problem pairs joined by a ";;;;" line) and a keyword dictionary, and runs.
# Crashing inputs are kept in <build>/fuzz-artifacts/. Exit status: libFuzzer's (0 = clean).
set -euo pipefail
seconds=${1:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${CORVID_FUZZ_BUILD_DIR:-$root/build-fuzz}
shared=${CORVID_SHARED_DIR:-$root/../shared}
sample=$shared/pddl/ipc-sample

CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DCORVID_FUZZ=ON \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" --target fuzz_pddl_parser -j"${CORVID_JOBS:-2}"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus" "$build/fuzz-artifacts"
n=0
for dir in "$sample"/*/; do
  [ -f "$dir/domain.pddl" ] || continue
  cp "$dir/domain.pddl" "$work/corpus/seed-$n.pddl"; n=$((n + 1))
  for prob in "$dir"/*.pddl; do
    [ "$(basename "$prob")" = domain.pddl ] && continue
    { cat "$dir/domain.pddl"; printf '\n;;;;\n'; cat "$prob"; } >"$work/corpus/seed-$n.pddl"
    n=$((n + 1))
  done
done
cat >"$work/pddl.dict" <<'DICT'
"(define"
"(domain"
"(problem"
"(:domain"
"(:requirements"
"(:types"
"(:constants"
"(:predicates"
"(:functions"
"(:action"
"(:derived"
":parameters"
":precondition"
":effect"
"(:objects"
"(:init"
"(:goal"
"(:metric minimize (total-cost))"
"(and"
"(or"
"(not"
"(imply"
"(exists"
"(forall"
"(when"
"(either"
"(increase (total-cost)"
"(= "
" - "
"?x"
"object"
"\x0a;;;;\x0a"
DICT
echo "fuzzing for ${seconds}s with $n seeds"
"$build/translators/fuzz_pddl_parser" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -dict="$work/pddl.dict" -artifact_prefix="$build/fuzz-artifacts/" -print_final_stats=1 \
  "$work/corpus"
