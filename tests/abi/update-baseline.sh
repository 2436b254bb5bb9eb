#!/bin/sh
# update-baseline.sh BUILD_DIR
# Record the ABI of the built libraries as the baseline that abi_compat and
# abi_enums compare against: tests/abi/lib*.so.0.abi (libabigail) and
# tests/abi/enums.txt (every public enumerator's and integer macro's value).
# Run it only at a release that fixes the ABI (before 1.0: a minor version,
# see docs/api-conventions.md "ABI and versions"), from a Release build of
# that release's tree, and commit the files with the release. Between
# releases the baseline is never regenerated: the ABI only grows.
#
# The baseline in the tree was recorded before 0.2.0, the first release
# since 0.1.0: the model, reference and sim modules and most of libsfdopt
# came after 0.1.0 and were never released, so their ABI is the one 0.2.0
# fixes.
set -eu
build=$1
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
for lib in rotorsfd sfdopt; do
  out=$here/lib$lib.so.0.abi
  # --exported-interfaces-only: without it libabigail 2.2 pairs a function
  # that another file of the library calls with that caller's declaration
  # and records it with no symbol, so abidiff would not check its signature
  # (14 of libsfdopt's functions, one of librotorsfd's).
  abidw --exported-interfaces-only --headers-dir "$root/include/rotorsfd" \
        --drop-private-types --no-corpus-path --no-show-locs --no-comp-dir-path \
        --out-file "$out" "$build/lib$lib.so"
  # compile-unit paths relative to the source tree: the same file on any machine
  sed -i "s|path='$root/|path='|" "$out"
  # every exported function has its declaration in the baseline
  missing=$(nm -D --defined-only "$build/lib$lib.so" | awk '$2 == "T" { sub(/@.*/, "", $3); print $3 }' |
            while read -r f; do
              grep -q "<function-decl name='$f' .*elf-symbol-id='$f@" "$out" || echo "$f"
            done)
  if [ -n "$missing" ]; then
    echo "update-baseline: $out lacks the declarations of:" >&2; echo "$missing" >&2; exit 1
  fi
done
cc=${CC:-cc}
{
  echo "# NAME VALUE of every public enumerator and integer macro (tests/abi/enum_values.py);"
  echo "# recorded by tests/abi/update-baseline.sh, never edited by hand"
  "${PYTHON3:-python3}" "$here/enum_values.py" list "$root/include" "$cc"
} > "$here/enums.txt"
