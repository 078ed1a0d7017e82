#!/usr/bin/env bash
# swellcheck's one-command set-up: installs the Debian packages that are
# missing, configures a Release build in build/, builds, then
#   ./swellcheck.sh verify [ARGS...]   runs `swellcheck verify --out runs ARGS...`
#   ./swellcheck.sh test [ARGS...]     runs the whole test suite (ctest ARGS...)
#   ./swellcheck.sh sanitize [ARGS...] builds build-sanitize/ with ASan and UBSan
#                                      and runs the unit and property tests there
#   ./swellcheck.sh ARGS...            runs `swellcheck ARGS...`
# Idempotent: with everything installed and built it only checks and runs.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${SWELLCHECK_BUILD_DIR:-$here/build}"

packages=(
  cmake g++ make pkg-config git
  libdeal.ii-dev libsundials-dev libgsl-dev libeigen3-dev libmetis-dev
  libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
  libcairo2-dev gnuplot-nox chromium
  yade tidy openmpi-bin libopenmpi-dev petsc-dev
)

say() { printf 'swellcheck.sh: %s\n' "$*" >&2; }

install_missing_packages() {
  local missing=() package
  for package in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q 'install ok installed'; then
      missing+=("$package")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { say "need root (or sudo) to install: ${missing[*]}"; exit 1; }
    sudo=(sudo)
  fi
  say "installing ${#missing[@]} Debian packages: ${missing[*]}"
  "${sudo[@]}" apt-get update -q
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends \
    "${missing[@]}"
}

configure_and_build() {
  if [ ! -f "$build/CMakeCache.txt" ]; then
    say "configuring a Release build in $build"
    cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
  fi
  cmake --build "$build" --parallel "$(nproc)"
}

install_missing_packages

if [ "${1:-}" = sanitize ]; then
  shift
  sanitize_build="${SWELLCHECK_SANITIZE_BUILD_DIR:-$here/build-sanitize}"
  if [ ! -f "$sanitize_build/CMakeCache.txt" ]; then
    say "configuring a Release build with AddressSanitizer and UBSan in $sanitize_build"
    cmake -S "$here" -B "$sanitize_build" -DCMAKE_BUILD_TYPE=Release \
      -DSWELLCHECK_SANITIZE=address,undefined >/dev/null
  fi
  cmake --build "$sanitize_build" --parallel "$(nproc)"
  cd "$sanitize_build"
  exec ctest --output-on-failure --parallel "$(nproc)" -L 'unit|property' "$@"
fi

configure_and_build

binary="$build/app/swellcheck"
case "${1:-}" in
  verify)
    shift
    exec "$binary" verify --out "${SWELLCHECK_OUT:-$here/runs}" "$@"
    ;;
  test)
    shift
    cd "$build"
    exec ctest --output-on-failure --parallel "$(nproc)" "$@"
    ;;
  "")
    exec "$binary" --help
    ;;
  *)
    exec "$binary" "$@"
    ;;
esac
