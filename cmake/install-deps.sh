#!/bin/sh
# Install the Debian packages rotorsfd needs to build and test, if missing.
# Works as root (apt-get directly) or through sudo; does nothing when all are
# present, so it also runs on machines without root where they are.
set -eu
# libgfortran-12-dev: `pkg-config --static` for OpenBLAS asks for -lgfortran (the
# install test links a static consumer that way); abigail-tools: the ABI check;
# libjansson-dev: model files; gnuplot-nox: `rotorsfd simulate --plot`;
# python3: the command-line test reads the command's JSON and CSV output;
# clang, libclang-rt-14-dev: the libFuzzer target (CI's fuzz pass,
# docs/fuzzing.md; clang 14 keeps libFuzzer's runtime in libclang-rt).
pkgs="build-essential cmake pkgconf libgsl-dev liblapacke-dev libopenblas-dev libcmocka-dev
      libgfortran-12-dev abigail-tools libjansson-dev gnuplot-nox python3
      clang libclang-rt-14-dev"
if ! command -v dpkg-query >/dev/null 2>&1; then
  echo "install-deps: not a Debian system; make sure these are installed: $pkgs" >&2
  exit 0
fi
missing=""
for p in $pkgs; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" = 0 ]; then
  sudo=""
elif command -v sudo >/dev/null 2>&1; then
  sudo="sudo"
else
  echo "install-deps: missing packages:$missing; run as root or install sudo" >&2
  exit 1
fi
echo "install-deps: installing$missing" >&2
$sudo apt-get update -qq
# shellcheck disable=SC2086
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends $missing >/dev/null
