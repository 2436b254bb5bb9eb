#!/bin/sh
# Install what is missing, build rotorsfd with its tests, and run them all.
#   sh tests/run-tests.sh            build dir: ./build (or $RSFD_BUILD_DIR)
#   RSFD_SANITIZE=address,undefined sh tests/run-tests.sh
#                                    the same under the sanitizers (own build dir)
#   RSFD_BUILD_DIR=build-scalar CFLAGS=-DRSFD_NO_VECTORS sh tests/run-tests.sh
#                                    the kernels' scalar path (CMake reads CFLAGS
#                                    when it first configures a build dir)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
san=${RSFD_SANITIZE:-}
if [ -n "$san" ]; then
  build=${RSFD_BUILD_DIR:-$root/build-sanitize}
  extra="-DCMAKE_BUILD_TYPE=Debug -DRSFD_SANITIZE=$san"
else
  build=${RSFD_BUILD_DIR:-$root/build}
  extra="-DCMAKE_BUILD_TYPE=Release"
fi
sh "$root/cmake/install-deps.sh"
# shellcheck disable=SC2086
cmake -S "$root" -B "$build" $extra -DRSFD_SANITIZE="$san" >/dev/null
cmake --build "$build" -j "$(nproc)" >/dev/null
cd "$build"
ctest --output-on-failure -j "$(nproc)"
