#!/usr/bin/env bash
# Takes two screenshots of player.html in headless Chromium and checks the page: no
# JavaScript error or console.error, the frame asked for is shown, and the two pictures
# (at two virtual times) differ.
#
#   bash scripts/screenshot-player.sh [--out DIR] [--cli PATH] [--times T1,T2]
#
#   --out DIR     where the PNGs go (default build/screenshots)
#   --cli PATH    the centibug binary (default build/centibug, else build-out/centibug)
#   --times A,B   the two virtual times [s] (default 5,20)
#
# Installs Debian's chromium if it is missing (as root, or through sudo). The page is driven
# by its address: player.html#t=5 shows the frame at 5 s, paused; it writes its state and an
# error count into <html data-frame=... data-time=... data-errors=...>, read back here with
# --dump-dom (docs/outputs.md).
set -euo pipefail

usage() {
  sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'
}

cd "$(dirname "${BASH_SOURCE[0]}")/.."
out_dir=build/screenshots
cli=
times=5,20
while (($# > 0)); do
  case "$1" in
    --out) out_dir=${2:?--out needs a folder}; shift 2 ;;
    --cli) cli=${2:?--cli needs a path}; shift 2 ;;
    --times) times=${2:?--times needs A,B}; shift 2 ;;
    -h | --help) usage; exit 0 ;;
    *) echo "screenshot-player.sh: unknown argument: $1" >&2; usage >&2; exit 1 ;;
  esac
done
IFS=, read -r t1 t2 <<<"$times"
[[ -n "${t1:-}" && -n "${t2:-}" ]] || { echo "screenshot-player.sh: --times needs A,B" >&2; exit 1; }

start_s=$(date +%s)
fail() { echo "screenshot-player.sh: FAIL: $*" >&2; exit 1; }

if [[ -z "$cli" ]]; then
  for candidate in build/centibug build-out/centibug; do
    if [[ -x "$candidate" ]]; then cli=$candidate; break; fi
  done
fi
[[ -n "$cli" && -x "$cli" ]] || fail "no centibug binary (build first, or pass --cli PATH)"

is_installed() {
  dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}
if ! is_installed chromium; then
  echo "screenshot-player.sh: installing chromium"
  as_root=()
  if [[ "$(id -u)" -ne 0 ]]; then
    command -v sudo >/dev/null || fail "need root or sudo to install chromium"
    as_root=(sudo)
  fi
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
    chromium
fi
command -v chromium >/dev/null || fail "chromium is not on PATH"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out_dir"
out_dir=$(cd "$out_dir" && pwd)

set +e
"$cli" run --out "$work/run" --quiet
rc=$?
set -e
# 0 = reached, 2 = not reached but written; anything else is a failure.
[[ $rc -eq 0 || $rc -eq 2 ]] || fail "$cli run exited with $rc"
[[ -s "$work/run/player.html" ]] || fail "no player.html written"

chrome() {
  # One profile per call: a fresh browser with nothing cached. The page has no network
  # resources; the flags keep Chromium itself off the network too.
  local profile
  profile=$(mktemp -d "$work/profile.XXXXXX")
  timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --disable-extensions --hide-scrollbars --mute-audio --user-data-dir="$profile" \
    --enable-logging=stderr --v=0 --window-size=1280,900 --virtual-time-budget=3000 "$@"
}

# The page's own console messages, as Chromium logs them to stderr.
console_errors() {
  grep -E 'CONSOLE' "$1" | grep -Ei 'error|uncaught|exception' || true
}

url="file://$work/run/player.html"
for k in 1 2; do
  if [[ $k -eq 1 ]]; then t=$t1; else t=$t2; fi
  png="$out_dir/player-t$t.png"
  rm -f "$png"
  chrome --screenshot="$png" "$url#t=$t" >"$work/shot$k.out" 2>"$work/shot$k.err" ||
    fail "chromium --screenshot failed for t=$t: $(tail -3 "$work/shot$k.err")"
  [[ -s "$png" ]] || fail "no screenshot for t=$t"
  errors=$(console_errors "$work/shot$k.err")
  [[ -z "$errors" ]] || fail "JavaScript console errors at t=$t: $errors"

  chrome --dump-dom "$url#t=$t" >"$work/dom$k.html" 2>"$work/dom$k.err" ||
    fail "chromium --dump-dom failed for t=$t: $(tail -3 "$work/dom$k.err")"
  errors=$(console_errors "$work/dom$k.err")
  [[ -z "$errors" ]] || fail "JavaScript console errors at t=$t: $errors"
  html_tag=$(grep -o -m1 '<html[^>]*>' "$work/dom$k.html" || true)
  attr() { sed -n "s/.* $1=\"\([^\"]*\)\".*/\1/p" <<<"$html_tag"; }
  [[ "$(attr data-ready)" == 1 ]] || fail "the player did not start at t=$t (no data-ready): $html_tag"
  [[ "$(attr data-errors)" == 0 ]] ||
    fail "the page recorded $(attr data-errors) error(s) at t=$t: $(attr data-error-messages)"
  shown=$(attr data-time)
  awk -v a="$shown" -v b="$t" 'BEGIN { exit !(a <= b + 1e-6 && a > b - 1.0) }' ||
    fail "asked for t=$t, the page shows t=$shown"
  [[ "$(attr data-playing)" == 0 ]] || fail "the page plays at t=$t; #t= must pause"
  declare "frame$k=$(attr data-frame)"
  declare "time$k=$shown"
done

png1="$out_dir/player-t$t1.png"
png2="$out_dir/player-t$t2.png"
[[ "${frame1:?}" != "${frame2:?}" ]] || fail "t=$t1 and t=$t2 show the same frame ($frame1)"
if cmp -s "$png1" "$png2"; then fail "the screenshots at t=$t1 and t=$t2 are identical"; fi

elapsed=$(($(date +%s) - start_s))
echo "screenshot-player.sh: ok: $png1 (frame $frame1, t=${time1:?} s) and $png2" \
  "(frame $frame2, t=${time2:?} s) differ, no JavaScript errors, ${elapsed} s"
