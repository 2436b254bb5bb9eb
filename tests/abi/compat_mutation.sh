#!/bin/sh
# compat_mutation.sh INCLUDE_DIR BASELINE_DIR LIBROTORSFD LIBSFDOPT
# check_compat.sh fails a library that lost a recorded function: each case
# renames one function in a copy of the baseline (so the built library no
# longer has it) and runs the check against the copy.
set -u
inc=$1 base=$2
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0

# removed LIB FUNCTION NODE
removed() {
  name=$(basename "$1" | sed 's/\.so.*//')
  gone=${2}_removed_by_test
  sed "s/'$2'/'$gone'/g; s/'$2@@$3'/'$gone@@$3'/g" "$base/$name.so.0.abi" > "$tmp/$name.so.0.abi"
  if cmp -s "$base/$name.so.0.abi" "$tmp/$name.so.0.abi"; then
    echo "FAIL: $2 is not in $base/$name.so.0.abi"; status=1; return
  fi
  out=$(sh "$here/check_compat.sh" "$inc" "$tmp" "$1" 2>&1)
  rc=$?
  if [ $rc -eq 1 ] && echo "$out" | grep -q "$gone"; then
    echo "ok: $name without $2: abi_compat fails as it should"
  else
    echo "FAIL: $name without $2: want a failure naming it, check_compat.sh exited $rc:"
    echo "$out"; status=1
  fi
}

removed "$3" rsfd_strerror RSFD_0
removed "$4" sfdopt_strerror SFDOPT_0
exit $status
