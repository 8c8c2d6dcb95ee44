#!/usr/bin/env bash
# Builds (through scripts/setup.sh) and runs every test: ctest, and in the Release build also
# the quick benchmark, the Python tests (pytest), the installed package and the player
# screenshot check.
#
#   bash scripts/test.sh             Release build in build/
#   bash scripts/test.sh --sanitize  ASan + UBSan build in build-asan/
set -euo pipefail

sanitize=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=1 ;;
    -h | --help) sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "test.sh: unknown argument: $arg" >&2; exit 1 ;;
  esac
done

cd "$(dirname "${BASH_SOURCE[0]}")/.."

if ((sanitize)); then
  bash scripts/setup.sh --sanitize
  build_dir=build-asan
  export ASAN_OPTIONS=detect_leaks=1
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
else
  bash scripts/setup.sh
  build_dir=build
fi

ctest --test-dir "$build_dir" --output-on-failure -j2

# The CI benchmark smoke test (Release only: the sanitizer build would take minutes):
# suites/quick.yaml with every planner, then a check that every run produced a real outcome
# (no run threw: outcome `error`) and that the summary and plots were written.
if ((!sanitize)); then
  out="$build_dir/bench-quick"
  rm -rf "$out"
  "$build_dir/centibug" bench suites/quick.yaml --jobs 2 --out "$out" --quiet
  for file in runs.csv summary.md path_ratio.svg success_rate.svg; do
    [[ -s "$out/$file" ]] || { echo "test.sh: bench wrote no $out/$file" >&2; exit 1; }
  done
  errors=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "outcome") col = i; next }
                    $col == "error" { ++n } END { print n + 0 }' "$out/runs.csv")
  if ((errors > 0)); then
    echo "test.sh: $errors bench run(s) failed with an error, see $out/runs.csv" >&2
    exit 1
  fi
  echo "test.sh: quick benchmark ok: $(($(wc -l <"$out/runs.csv") - 1)) runs, summary in $out/summary.md"

  # The Python bindings, with Debian's interpreter (the one pybind11-dev and numpy are for).
  CENTIBUG_BUILD_DIR="$PWD/$build_dir" /usr/bin/python3 -m pytest -q -p no:cacheprovider python/tests

  # The library as a consumer sees it: installed into a temporary prefix, used by
  # examples/cmake-consumer through find_package, same trace hash as the CLI.
  bash scripts/check-install.sh

  # The player as a person sees it: headless Chromium at two virtual times, no JS error.
  bash scripts/screenshot-player.sh --cli "$build_dir/centibug" --out "$build_dir/screenshots"
fi
