#!/usr/bin/env bash
# Builds the libFuzzer targets in fuzz/ with clang (ASan + UBSan, build-fuzz/) and runs each
# for a bounded time or number of inputs, one target at a time (docs/fuzzing.md).
#
#   bash scripts/fuzz.sh                     every target for 20 s (the CI mode, ~3.5 min)
#   bash scripts/fuzz.sh --seconds 600       every target for 600 s
#   bash scripts/fuzz.sh --runs 1000000      every target for 10^6 inputs (a campaign)
#   bash scripts/fuzz.sh --targets pgm,suite --seconds 60
#   bash scripts/fuzz.sh --build-only | --no-build | --list
#
# Options: --corpus-dir DIR keeps the corpus each target grows (default build-fuzz/corpus;
# the committed seeds in fuzz/corpus/ are only read). Findings go to build-fuzz/artifacts/
# <target>/ (crash-*, leak-*, timeout-*, oom-*), logs to build-fuzz/logs/. Exit status 1 on
# any crash, leak, timeout (-timeout=10 s per input) or out-of-memory (2 GB), else 0.
# Installs clang, libclang-rt-14-dev and the build dependencies if missing (Debian 12, as
# root or with sudo). CENTIBUG_JOBS sets the build's parallel jobs (default 2).
set -euo pipefail

usage() {
  sed -n '2,17p' "$0" | sed 's/^# \{0,1\}//'
}

cd "$(dirname "${BASH_SOURCE[0]}")/.."

all_targets=(scenario suite ros_map pgm movingai_map movingai_scen eth_tracks runs_csv simulate)
seconds=20
runs=""
targets_arg=""
build=1
run=1
corpus_root=build-fuzz/corpus
build_dir=build-fuzz

while (($# > 0)); do
  case "$1" in
    --seconds) seconds="${2:?--seconds needs a value}"; runs=""; shift 2 ;;
    --runs) runs="${2:?--runs needs a value}"; shift 2 ;;
    --targets) targets_arg="${2:?--targets needs a comma-separated list}"; shift 2 ;;
    --corpus-dir) corpus_root="${2:?--corpus-dir needs a folder}"; shift 2 ;;
    --build-only) run=0; shift ;;
    --no-build) build=0; shift ;;
    --list) printf '%s\n' "${all_targets[@]}"; exit 0 ;;
    -h | --help) usage; exit 0 ;;
    *) echo "fuzz.sh: unknown argument: $1" >&2; usage >&2; exit 1 ;;
  esac
done
for value in "$seconds" ${runs:+"$runs"}; do
  [[ "$value" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: expected a positive integer, got '$value'" >&2; exit 1; }
done

targets=("${all_targets[@]}")
if [[ -n "$targets_arg" ]]; then
  IFS=, read -r -a targets <<<"$targets_arg"
  for target in "${targets[@]}"; do
    [[ " ${all_targets[*]} " == *" $target "* ]] ||
      { echo "fuzz.sh: unknown target '$target' (one of: ${all_targets[*]})" >&2; exit 1; }
  done
fi

# --- packages (only those missing, as scripts/setup.sh) ------------------------------------
packages=(clang libclang-rt-14-dev llvm cmake build-essential libyaml-cpp-dev nlohmann-json3-dev
          libcli11-dev libfmt-dev)
is_installed() {
  dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}
if ((build)); then
  missing=()
  for package in "${packages[@]}"; do
    is_installed "$package" || missing+=("$package")
  done
  if ((${#missing[@]} > 0)); then
    echo "fuzz.sh: installing ${missing[*]}"
    as_root=()
    if [[ "$(id -u)" -ne 0 ]]; then
      command -v sudo >/dev/null || { echo "fuzz.sh: need root or sudo to install packages" >&2; exit 1; }
      as_root=(sudo)
    fi
    "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
    "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
      "${missing[@]}"
  fi
fi

# --- build ---------------------------------------------------------------------------------
if ((build)); then
  cmake_args=(-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo
              # -O2 with debug info and assertions on (no NDEBUG); libstdc++'s bounds checks.
              "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g -D_GLIBCXX_ASSERTIONS"
              -DCENTIBUG_FUZZ=ON -DCENTIBUG_SANITIZE=ON -DCENTIBUG_TESTS=OFF
              -DCENTIBUG_BENCHMARKS=OFF -DCENTIBUG_WERROR=OFF)
  command -v ccache >/dev/null && cmake_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  CC=clang CXX=clang++ cmake -S . -B "$build_dir" "${cmake_args[@]}" >/dev/null
  cmake --build "$build_dir" -j"${CENTIBUG_JOBS:-2}" --target "${targets[@]/%/_fuzz}"
fi
((run)) || exit 0

# --- run -----------------------------------------------------------------------------------
export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
mkdir -p "$build_dir/logs"
failed=0
summary=()
for target in "${targets[@]}"; do
  binary="$build_dir/fuzz/${target}_fuzz"
  [[ -x "$binary" ]] || { echo "fuzz.sh: $binary is not built (drop --no-build)" >&2; exit 1; }
  corpus="$corpus_root/$target"
  artifacts="$build_dir/artifacts/$target"
  log="$build_dir/logs/$target.log"
  mkdir -p "$corpus" "$artifacts"
  flags=(-timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1
         -artifact_prefix="$artifacts/")
  if [[ -n "$runs" ]]; then flags+=(-runs="$runs"); else flags+=(-max_total_time="$seconds"); fi
  case "$target" in
    scenario | suite | simulate | ros_map) flags+=(-dict=fuzz/dict/yaml.dict) ;;
    pgm) flags+=(-dict=fuzz/dict/pgm.dict) ;;
    runs_csv) flags+=(-dict=fuzz/dict/csv.dict) ;;
    movingai_map | movingai_scen) flags+=(-dict=fuzz/dict/movingai.dict) ;;
  esac
  before=$(find "$artifacts" -type f | sort)
  start=$SECONDS
  if [[ -n "$runs" ]]; then budget="$runs inputs"; else budget="$seconds s"; fi
  echo "fuzz.sh: $target: $budget (log $log)"
  status=0
  # The first folder receives new inputs; the committed seeds are only read.
  "$binary" "${flags[@]}" "$corpus" "fuzz/corpus/$target" >"$log" 2>&1 || status=$?
  elapsed=$((SECONDS - start))
  after=$(find "$artifacts" -type f | sort)
  # slow-unit-* (libFuzzer keeps the slowest input it saw; it stayed within -timeout) is not a finding.
  new=$(comm -13 <(echo "$before") <(echo "$after") | sed '/^$/d' | grep -v '/slow-unit-' || true)
  new_count=$(echo -n "$new" | grep -c . || true)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  units=$(find "$corpus" -type f | wc -l)
  line=$(printf '%-14s execs %-10s exec/s %-7s corpus %-6s time %4ss new findings %s' \
    "$target" "${execs:-?}" "${rate:-?}" "$units" "$elapsed" "$new_count")
  if ((status != 0 || new_count > 0)); then
    failed=1
    line+="  FAILED (exit $status)"
    echo "fuzz.sh: $target FAILED; the end of $log:" >&2
    tail -n 40 "$log" >&2
    [[ -z "$new" ]] || { echo "fuzz.sh: new findings:" >&2; echo "$new" >&2; }
  fi
  summary+=("$line")
done

echo "fuzz.sh: summary"
printf '  %s\n' "${summary[@]}"
if ((failed)); then
  echo "fuzz.sh: findings in $build_dir/artifacts/: minimise with" \
    "'$build_dir/fuzz/<target>_fuzz -minimize_crash=1 -runs=100000 FILE' and keep them in" \
    "tests/data/fuzz-regressions/<target>/" >&2
  exit 1
fi
