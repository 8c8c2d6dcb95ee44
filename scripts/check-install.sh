#!/usr/bin/env bash
# Checks the installed CMake package end to end: builds centibug (Release), installs it into
# a temporary prefix, builds examples/cmake-consumer against that prefix with
# find_package(centibug), runs it on scenarios/u_trap.yaml and compares the trace hash it
# prints with the "trace_hash" that `centibug run` writes into result.json.
#
#   bash scripts/check-install.sh
#
# Reuses build/ if it is configured Release; otherwise builds the libraries and the CLI
# (no tests, no Python module) into build-install-check/.
# CENTIBUG_JOBS overrides the number of parallel build jobs (default: nproc).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
jobs="${CENTIBUG_JOBS:-$(nproc)}"
scenario=scenarios/u_trap.yaml

fail() {
  echo "check-install.sh: FAILED: $*" >&2
  exit 1
}

build_dir=build
options=(-DCMAKE_BUILD_TYPE=Release)
if [[ ! -f build/CMakeCache.txt ]] ||
   ! grep -qx 'CMAKE_BUILD_TYPE:STRING=Release' build/CMakeCache.txt; then
  # Our own build needs only the libraries and the CLI.
  build_dir=build-install-check
  options+=(-DCENTIBUG_TESTS=OFF -DCENTIBUG_PYTHON=OFF)
  echo "check-install.sh: build/ is not a configured Release build; using $build_dir/"
fi
configure_log=$(mktemp)
cmake -S . -B "$build_dir" "${options[@]}" >"$configure_log" 2>&1 ||
  { cat "$configure_log" >&2; rm -f "$configure_log"; fail "configure of $build_dir failed"; }
rm -f "$configure_log"
cmake --build "$build_dir" -j"$jobs" || fail "build of $build_dir failed"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix="$work/prefix"
cmake --install "$build_dir" --prefix "$prefix" >"$work/install.log" ||
  { cat "$work/install.log" >&2; fail "cmake --install $build_dir failed"; }
for file in include/centibug/scenario.h bin/centibug; do
  [[ -e "$prefix/$file" ]] || fail "the install has no $file"
done
config=$(find "$prefix" -name centibugConfig.cmake -print -quit)
[[ -n "$config" ]] || fail "the install has no centibugConfig.cmake"
[[ -f "$(dirname "$config")/centibugConfigVersion.cmake" ]] ||
  fail "the install has no centibugConfigVersion.cmake"

# The consumer sees only the prefix, not this source tree or its build.
cmake -S examples/cmake-consumer -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" >"$work/consumer-configure.log" ||
  { cat "$work/consumer-configure.log" >&2; fail "configure of examples/cmake-consumer failed"; }
cmake --build "$work/consumer" -j"$jobs" >"$work/consumer-build.log" ||
  { cat "$work/consumer-build.log" >&2; fail "build of examples/cmake-consumer failed"; }
# The determinism flag must have come with centibug::centibug.
grep -rq -- '-ffp-contract=off' "$work/consumer/CMakeFiles/run_scenario.dir/flags.make" ||
  fail "the consumer was not compiled with -ffp-contract=off"

set +e
line=$("$work/consumer/run_scenario" "$scenario")
consumer_status=$?
"$build_dir/centibug" run "$scenario" --out "$work/run" --quiet >/dev/null
cli_status=$?
set -e
echo "check-install.sh: consumer: $line"
[[ "$consumer_status" -eq "$cli_status" ]] ||
  fail "consumer exited $consumer_status, centibug run exited $cli_status"
consumer_hash=$(sed -n 's/.*trace_hash \([0-9a-f]\{16\}\)$/\1/p' <<<"$line")
cli_hash=$(sed -n 's/.*"trace_hash": *"\([0-9a-f]\{16\}\)".*/\1/p' "$work/run/result.json")
[[ -n "$consumer_hash" ]] || fail "no trace hash in the consumer's output: $line"
[[ -n "$cli_hash" ]] || fail "no trace_hash in $work/run/result.json"
[[ "$consumer_hash" == "$cli_hash" ]] ||
  fail "trace hash differs: consumer $consumer_hash, centibug run $cli_hash"

echo "check-install.sh: ok: installed from $build_dir/, consumer built with find_package(centibug)," \
     "$scenario trace_hash $cli_hash matches centibug run"
