#!/bin/sh
# exports_mutation.sh CC
# check_exports.sh fails a library whose exports are unversioned, in another
# version node, in a non-default version or unprefixed: each case links a
# two-function librotorsfd.so.0 stand-in the wrong way and runs the check.
set -u
cc=$1
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
printf 'int rsfd_a(void) { return 1; }\nint rsfd_b(void) { return 2; }\n' > "$tmp/lib.c"

# case WHAT WANT VERSION-SCRIPT [EXTRA-SOURCE]: WANT is pass or fail
case_() {
  rm -f "$tmp/librotorsfd.so"
  printf '%s\n' "${4:-}" > "$tmp/extra.c"
  if [ -n "$3" ]; then
    printf '%s\n' "$3" > "$tmp/lib.map"
    map="-Wl,--version-script=$tmp/lib.map"
  else
    map=""
  fi
  # shellcheck disable=SC2086
  if ! "$cc" -shared -fPIC -o "$tmp/librotorsfd.so" -Wl,-soname,librotorsfd.so.0 $map \
       "$tmp/lib.c" "$tmp/extra.c"; then
    echo "FAIL: $1: the stand-in did not link"; status=1; return
  fi
  out=$(sh "$here/check_exports.sh" "$tmp/librotorsfd.so" rsfd_ RSFD_0 2>&1)
  rc=$?
  case "$2:$rc" in
    pass:0) echo "ok: $1: passes as it should" ;;
    fail:1) echo "ok: $1: fails as it should" ;;
    *) echo "FAIL: $1: want $2, check_exports.sh exited $rc:"; echo "$out"; status=1 ;;
  esac
}

case_ "all rsfd_*@@RSFD_0" pass 'RSFD_0 { global: rsfd_*; local: *; };'
case_ "unversioned exports" fail ''
case_ "another node, RSFD_1" fail 'RSFD_1 { global: rsfd_*; local: *; };'
case_ "a second node beside RSFD_0" fail \
  'RSFD_0 { global: rsfd_a; local: *; }; RSFD_1 { global: rsfd_b; } RSFD_0;'
case_ "a non-default version rsfd_b@RSFD_0" fail 'RSFD_0 { global: rsfd_*; local: *; };' \
  '__asm__(".symver rsfd_c, rsfd_b@RSFD_0"); int rsfd_c(void) { return 3; }'
case_ "an unprefixed export" fail 'RSFD_0 { global: rsfd_*; helper; local: *; };' \
  'int helper(void) { return 4; }'
exit $status
