#!/usr/bin/env bash
# Installs the build dependencies (Debian 12 packages, only those missing) and builds
# centibug. Safe to run again: installed packages are skipped, the build is incremental.
#
#   bash scripts/setup.sh             Release build in build/
#   bash scripts/setup.sh --sanitize  ASan + UBSan build (RelWithDebInfo) in build-asan/
#
# CENTIBUG_JOBS overrides the number of parallel build jobs (default: nproc).
set -euo pipefail

usage() {
  sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
}

sanitize=0
for arg in "$@"; do
  case "$arg" in
    --sanitize) sanitize=1 ;;
    -h | --help) usage; exit 0 ;;
    *) echo "setup.sh: unknown argument: $arg" >&2; usage >&2; exit 1 ;;
  esac
done

cd "$(dirname "${BASH_SOURCE[0]}")/.."

packages=(build-essential cmake libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libfmt-dev
          libgtest-dev libgmock-dev libbenchmark-dev libbox2d-dev python3-matplotlib
          pybind11-dev python3-dev python3-numpy python3-pytest python3-yaml)

is_installed() {
  dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}

missing=()
for package in "${packages[@]}"; do
  is_installed "$package" || missing+=("$package")
done

if ((${#missing[@]} > 0)); then
  echo "setup.sh: installing ${missing[*]}"
  as_root=()
  if [[ "$(id -u)" -ne 0 ]]; then
    command -v sudo >/dev/null || { echo "setup.sh: need root or sudo to install packages" >&2; exit 1; }
    as_root=(sudo)
  fi
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends \
    "${missing[@]}"
fi

if ((sanitize)); then
  build_dir=build-asan
  # The Python module would need the sanitizer runtime preloaded into python3: the
  # bindings are tested in the Release build.
  cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCENTIBUG_SANITIZE=ON -DCENTIBUG_PYTHON=OFF)
else
  build_dir=build
  cmake_args=(-DCMAKE_BUILD_TYPE=Release -DCENTIBUG_SANITIZE=OFF)
fi
# ccache, when the machine has it, makes rebuilds (and other checkouts) fast; not needed.
if command -v ccache >/dev/null; then
  cmake_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  export CCACHE_BASEDIR="$PWD"
fi

jobs="${CENTIBUG_JOBS:-$(nproc)}"
cmake -S . -B "$build_dir" "${cmake_args[@]}"
cmake --build "$build_dir" -j"$jobs"

# `import centibug` for Debian's /usr/bin/python3: a .pth file naming the build's python/
# folder (in /usr/local, which Debian's python3 reads and apt never touches).
if ((!sanitize)); then
  site_dir=$(/usr/bin/python3 -c 'import sys; print(f"/usr/local/lib/python{sys.version_info[0]}.{sys.version_info[1]}/dist-packages")')
  if [[ -w "$(dirname "$site_dir")" || "$(id -u)" -eq 0 ]]; then
    mkdir -p "$site_dir"
    echo "$PWD/$build_dir/python" >"$site_dir/centibug.pth"
    echo "setup.sh: /usr/bin/python3 imports centibug from $PWD/$build_dir/python ($site_dir/centibug.pth)"
  else
    echo "setup.sh: not root: for Python use PYTHONPATH=$PWD/$build_dir/python /usr/bin/python3"
  fi
fi

echo "setup.sh: build directory: $build_dir"
