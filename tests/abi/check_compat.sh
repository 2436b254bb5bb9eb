#!/bin/sh
# check_compat.sh INCLUDE_DIR BASELINE_DIR LIB...
# Compare each built library with its recorded ABI (libabigail's abidiff,
# public headers only). Any removed or changed function or variable fails
# (abidiff's exit status alone flags only some of them as incompatible, a
# changed parameter type among those it does not); pure additions pass.
# --exported-interfaces-only as in update-baseline.sh: every exported
# function is compared with its declaration.
set -u
inc=$1 base=$2
shift 2
status=0
for lib in "$@"; do
  name=$(basename "$lib" | sed 's/\.so.*//')
  out=$(abidiff --exported-interfaces-only --headers-dir1 "$inc" --headers-dir2 "$inc" "$base/$name.so.0.abi" "$lib" 2>&1)
  rc=$?
  # "Functions changes summary: R Removed, C Changed (F filtered out), A Added functions",
  # "Function symbols changes summary: R Removed, A Added function symbols not referenced by debug info"
  broken=$(echo "$out" | grep 'changes summary:' | grep -oE '[0-9]+ (Removed|Changed)' |
           awk '{ n += $1 } END { print n + 0 }')
  if [ $((rc & 3)) -ne 0 ]; then
    echo "FAIL: $name: abidiff could not compare (exit $rc):"; echo "$out"; status=1
  elif [ $((rc & 8)) -ne 0 ] || [ "$broken" -ne 0 ]; then
    echo "FAIL: $name: ABI incompatible with $base/$name.so.0.abi:"; echo "$out"; status=1
  elif [ $((rc & 4)) -ne 0 ]; then
    echo "ok: $name: compatible additions since the baseline:"; echo "$out"
  else
    echo "ok: $name: ABI identical to the baseline"
  fi
done
exit $status
