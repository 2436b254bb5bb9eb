#!/bin/sh
# run.sh BUILD_DIR SOURCE_DIR CC CMAKE
# Install the build to a temporary prefix, then build and run consumers
# through pkg-config (shared and --static) and through find_package: one of
# both libraries, and one of libsfdopt alone whose link lines must name
# neither GSL nor jansson.
set -eu
build=$1 src=$2 cc=$3 cmake=$4
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix
"$cmake" --install "$build" --prefix "$prefix" >"$tmp/install.log"
libdir=$(dirname "$(find "$prefix" -name rotorsfd.pc | head -n 1)")/..
libdir=$(cd "$libdir" && pwd)
test -f "$prefix/include/rotorsfd/rotorsfd.h" && test -f "$prefix/include/rotorsfd/sfdopt/sfdopt.h"
test -f "$libdir/librotorsfd.so.0" && test -f "$libdir/libsfdopt.so.0"
test -f "$libdir/librotorsfd.a" && test -f "$libdir/libsfdopt.a"
test -f "$prefix/share/rotorsfd/models/reference.json"
# the documentation: the man page (which man renders), the pages of docs/
# but not the study's report, and --help naming where they are
test -f "$prefix/share/man/man1/rotorsfd.1"
if command -v man >/dev/null 2>&1; then
  man -l "$prefix/share/man/man1/rotorsfd.1" 2>/dev/null | grep -q 'rotorsfd study'
fi
for page in README.md cli.md study.md model-file.md api-conventions.md; do
  test -f "$prefix/share/doc/rotorsfd/$page"
done
test ! -e "$prefix/share/doc/rotorsfd/study"
docdir=$(cd "$prefix/share/doc/rotorsfd" && pwd -P)
"$prefix/bin/rotorsfd" --help | grep -q -F "$docdir/cli.md" ||
  { echo "FAIL: rotorsfd --help does not name $docdir/cli.md"; exit 1; }
"$prefix/bin/rotorsfd" study --help | grep -q -F "$docdir/study.md" ||
  { echo "FAIL: rotorsfd study --help does not name $docdir/study.md"; exit 1; }
# the installed command finds its library without LD_LIBRARY_PATH, and the
# installed reference model file loads
"$prefix/bin/rotorsfd" --version
"$prefix/bin/rotorsfd" simulate --model "$prefix/share/rotorsfd/models/reference.json" \
  --transient-revs 1 --record-revs 1 --quiet >/dev/null

# fail if a consumer meant to be static still needs a shared rotorsfd library
assert_static() {
  if readelf -d "$1" | grep -q -e 'librotorsfd' -e 'libsfdopt'; then
    echo "FAIL: $2 still links a shared rotorsfd library"; exit 1
  fi
}
# fail if a link line (or a program's needed libraries) of libsfdopt alone
# names GSL or jansson
assert_no_rotorsfd_deps() {
  if printf '%s\n' "$1" | grep -q -i -e 'gsl' -e 'jansson'; then
    echo "FAIL: $2 names GSL or jansson: $1"; exit 1
  fi
}

export PKG_CONFIG_PATH="$libdir/pkgconfig"
echo "pkg-config: $(pkg-config --modversion rotorsfd sfdopt | tr '\n' ' ')"
# shellcheck disable=SC2046
"$cc" -std=c99 -o "$tmp/pc_shared" "$src/consumer.c" $(pkg-config --cflags --libs rotorsfd sfdopt)
LD_LIBRARY_PATH="$libdir" "$tmp/pc_shared"
# the README's link line, as written: its rpath finds the library in a
# non-system prefix without LD_LIBRARY_PATH
# shellcheck disable=SC2046
"$cc" -std=c99 -o "$tmp/pc_rpath" "$src/consumer.c" $(pkg-config --cflags --libs rotorsfd sfdopt) \
  -Wl,-rpath,"$(pkg-config --variable=libdir rotorsfd)"
env -u LD_LIBRARY_PATH "$tmp/pc_rpath"
# static: our archives, and every library `pkg-config --static` names for them
deps=$(pkg-config --static --libs rotorsfd sfdopt | tr ' ' '\n' |
       grep -v -e '^-lrotorsfd$' -e '^-lsfdopt$' | tr '\n' ' ')
# shellcheck disable=SC2046,SC2086
"$cc" -std=c99 -o "$tmp/pc_static" "$src/consumer.c" $(pkg-config --cflags rotorsfd sfdopt) \
  "$libdir/librotorsfd.a" "$libdir/libsfdopt.a" $deps
assert_static "$tmp/pc_static" "the pkg-config --static consumer"
"$tmp/pc_static"

# libsfdopt alone: neither its .pc file nor its archive needs GSL or jansson
sfdopt_shared=$(pkg-config --cflags --libs sfdopt)
sfdopt_static=$(pkg-config --static --libs sfdopt)
assert_no_rotorsfd_deps "$sfdopt_shared" "pkg-config --cflags --libs sfdopt"
assert_no_rotorsfd_deps "$sfdopt_static" "pkg-config --static --libs sfdopt"
undefined=$(nm -u "$libdir/libsfdopt.a" | grep -e ' gsl_' -e ' json_' || true)
assert_no_rotorsfd_deps "$undefined" "libsfdopt.a's undefined symbols"
# shellcheck disable=SC2086
"$cc" -std=c99 -o "$tmp/pc_sfdopt_shared" "$src/consumer_sfdopt.c" $sfdopt_shared
assert_no_rotorsfd_deps "$(LD_LIBRARY_PATH="$libdir" ldd "$tmp/pc_sfdopt_shared")" \
  "the pkg-config sfdopt consumer's libraries"
LD_LIBRARY_PATH="$libdir" "$tmp/pc_sfdopt_shared"
deps=$(printf '%s\n' $sfdopt_static | grep -v -e '^-lsfdopt$' | tr '\n' ' ')
# shellcheck disable=SC2046,SC2086
"$cc" -std=c99 -o "$tmp/pc_sfdopt_static" "$src/consumer_sfdopt.c" $(pkg-config --cflags sfdopt) \
  "$libdir/libsfdopt.a" $deps
assert_static "$tmp/pc_sfdopt_static" "the pkg-config --static sfdopt consumer"
assert_no_rotorsfd_deps "$(ldd "$tmp/pc_sfdopt_static")" \
  "the pkg-config --static sfdopt consumer's libraries"
"$tmp/pc_sfdopt_static"

"$cmake" -S "$src" -B "$tmp/cmake-build" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_C_COMPILER="$cc" >"$tmp/cmake.log" || { cat "$tmp/cmake.log"; exit 1; }
"$cmake" --build "$tmp/cmake-build" >"$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
LD_LIBRARY_PATH="$libdir" "$tmp/cmake-build/consumer_shared"
assert_static "$tmp/cmake-build/consumer_static" "rotorsfd::rotorsfd_static"
"$tmp/cmake-build/consumer_static"
for kind in shared static; do
  exe=$tmp/cmake-build/consumer_sfdopt_$kind
  assert_no_rotorsfd_deps "$(cat "$tmp/cmake-build/CMakeFiles/consumer_sfdopt_$kind.dir/link.txt")" \
    "rotorsfd::sfdopt's $kind link line"
  assert_no_rotorsfd_deps "$(LD_LIBRARY_PATH="$libdir" ldd "$exe")" "consumer_sfdopt_$kind's libraries"
  LD_LIBRARY_PATH="$libdir" "$exe"
done
assert_static "$tmp/cmake-build/consumer_sfdopt_static" "rotorsfd::sfdopt_static"
echo "install_consumers: pkg-config (shared, static) and find_package (shared, static) consumers" \
  "of both libraries and of libsfdopt alone ran"
