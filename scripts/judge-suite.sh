#!/usr/bin/env bash
# Runs a benchmark suite shard by shard with `centibug bench --traces --dump`, judges every
# run with the independent body judge (tests/judge/body_judge.py), deletes that shard's
# traces, and at the end prints the totals per planner and kind and merges the shards'
# runs.csv into --out (so the same pass is also the benchmark run). See docs/benchmarks.md,
# "Judging a suite".
#
#   scripts/judge-suite.sh SUITE.yaml [--shards N] [--jobs J] [--out DIR] [--cli PATH]
#                          [--keep-violating] [--no-plots] [--state DIR]
#
# --shards N   run the suite as N shards, one after the other (default 1); at most one
#              shard's traces are on disk at a time
# --jobs J     worker threads of each bench run (default 2)
# --out DIR    merged runs.csv, summary.md, plots and body_judge.json / body_judge.txt
#              (default bench-out/<suite stem>-judged)
# --cli PATH   the centibug binary (default build/centibug)
# --keep-violating  keep the trace folders (and scenario files) of runs with violations
#              in DIR/violating/ instead of deleting them
# --state DIR  keep each shard's runs.csv and judge report in DIR (csv-K/, judge-K.json)
#              instead of a temporary folder, and skip a shard that DIR already has: a run
#              stopped part-way resumes where it stopped (same suite, --shards and binary)
# Exit code: 0 every run clean, 1 some run has a violation, 2 bad input or a failed step.
set -euo pipefail

usage() { sed -n '7,22p' "$0" | sed 's/^# \{0,1\}//'; }
fail() { echo "judge-suite.sh: $*" >&2; exit 2; }

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
suite="" shards=1 jobs=2 out="" cli="$root/build/centibug" keep=0 plots=() state=""
while (($#)); do
  case "$1" in
    --shards) shards="${2:?--shards needs N}"; shift 2 ;;
    --jobs) jobs="${2:?--jobs needs J}"; shift 2 ;;
    --out) out="${2:?--out needs DIR}"; shift 2 ;;
    --cli) cli="${2:?--cli needs PATH}"; shift 2 ;;
    --keep-violating) keep=1; shift ;;
    --no-plots) plots=(--no-plots); shift ;;
    --state) state="${2:?--state needs DIR}"; shift 2 ;;
    -h | --help) usage; exit 0 ;;
    -*) usage >&2; fail "unknown option: $1" ;;
    *) [[ -z "$suite" ]] || fail "one suite only (got '$suite' and '$1')"; suite="$1"; shift ;;
  esac
done
[[ -n "$suite" ]] || { usage >&2; fail "give a suite file"; }
[[ -f "$suite" ]] || fail "$suite: no such file"
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || fail "--shards: expected a positive integer, got '$shards'"
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || fail "--jobs: expected a positive integer, got '$jobs'"
[[ -x "$cli" ]] || fail "$cli: not an executable (build it, or give --cli)"
python=/usr/bin/python3   # the interpreter with numpy and python3-yaml
"$python" -c 'import numpy, yaml' 2>/dev/null ||
  fail "$python needs numpy and yaml (apt-get install python3-numpy python3-yaml)"
judge="$root/tests/judge/body_judge.py"
stem="$(basename "$suite" .yaml)"
out="${out:-bench-out/$stem-judged}"
mkdir -p "$out"

work="$(mktemp -d "${TMPDIR:-/tmp}/judge-suite.XXXXXX")"
trap 'rm -rf "$work"' EXIT
keep_dir="$work"
if [[ -n "$state" ]]; then
  mkdir -p "$state"
  keep_dir="$state"
fi

csvs=() reports=()
for ((k = 1; k <= shards; ++k)); do
  if [[ -n "$state" && -f "$keep_dir/judge-$k.json" && -f "$keep_dir/csv-$k/runs.csv" ]]; then
    echo "judge-suite.sh: shard $k/$shards: judged before, kept ($keep_dir)" >&2
    csvs+=("$keep_dir/csv-$k/runs.csv")
    reports+=("$keep_dir/judge-$k.json")
    continue
  fi
  shard="$work/shard-$k"
  echo "judge-suite.sh: shard $k/$shards: bench" >&2
  "$cli" bench "$suite" --shard "$k/$shards" --jobs "$jobs" --no-plots --quiet \
    --out "$shard/bench" --dump "$shard/dump" --traces "$shard/traces" ||
    fail "shard $k/$shards: centibug bench failed"
  mkdir -p "$shard/traces"   # a shard without runs writes no folder
  # Every run that did not throw must have its traces (error runs have none).
  expected=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "outcome") col = i; next }
                      $col != "error" { ++n } END { print n + 0 }' "$shard/bench/runs.csv")
  found=$(find "$shard/traces" -mindepth 1 -maxdepth 1 -type d | wc -l)
  ((found == expected)) || fail "shard $k/$shards: $found trace folders for $expected runs"
  echo "judge-suite.sh: shard $k/$shards: judging $found runs" >&2
  status=0
  "$python" "$judge" --traces "$shard/traces" --dump "$shard/dump" --json \
    >"$work/judge-$k.json.part" || status=$?
  ((status <= 1)) || fail "shard $k/$shards: the judge could not read a run (exit $status)"
  if ((keep && status == 1)); then
    mkdir -p "$out/violating"
    "$python" - "$work/judge-$k.json.part" "$shard" "$out/violating" <<'PY'
import json, os, shutil, sys
report, shard, dest = sys.argv[1:]
for run in json.load(open(report))["runs"]:
    if not run["clean"]:
        stem = os.path.basename(run["run"])
        shutil.copytree(run["run"], os.path.join(dest, stem), dirs_exist_ok=True)
        shutil.copy(os.path.join(shard, "dump", stem + ".yaml"), os.path.join(dest, stem))
PY
  fi
  mkdir -p "$keep_dir/csv-$k"
  cp "$shard/bench/runs.csv" "$shard/bench/skipped.csv" "$keep_dir/csv-$k/"
  # The report last: a shard counts as done only once both are in place.
  mv "$work/judge-$k.json.part" "$keep_dir/judge-$k.json"
  rm -rf "$shard"   # this shard's traces: disk use stays at one shard
  csvs+=("$keep_dir/csv-$k/runs.csv")
  reports+=("$keep_dir/judge-$k.json")
done

"$cli" bench --merge "${csvs[@]}" --out "$out" --quiet "${plots[@]}" ||
  fail "merging the shards' runs.csv failed"
status=0
"$python" "$judge" --merge "${reports[@]}" --out "$out/body_judge.json" \
  >"$out/body_judge.txt" || status=$?
((status <= 1)) || fail "joining the judge reports failed (exit $status)"
# The totals (the last lines) on stdout; the violating runs are in body_judge.txt / .json.
grep -v '^ \|: VIOLATIONS' "$out/body_judge.txt" || true
echo "judge-suite.sh: $out/runs.csv, summary.md, body_judge.json, body_judge.txt" >&2
exit "$status"
