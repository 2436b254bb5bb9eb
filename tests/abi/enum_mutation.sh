#!/bin/sh
# enum_mutation.sh INCLUDE_DIR BASELINE CC [PYTHON3]
# The enum check (enum_values.py) fails when a recorded constant is
# renumbered or removed, and passes an added one: each case copies the public
# headers, changes one thing, and runs the check on the copy.
set -u
inc=$1 base=$2 cc=$3 py=${4:-python3}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0

# mutate WHAT WANT HEADER SED-SCRIPT: WANT is pass or fail; WHAT begins with
# the constant the check must name (as removed, renumbered or added)
mutate() {
  const=${1%% *}
  rm -rf "$tmp/include" && cp -R "$inc" "$tmp/include"
  if [ -n "$3" ]; then
    sed -i "$4" "$tmp/include/$3"
    if cmp -s "$inc/$3" "$tmp/include/$3"; then
      echo "FAIL: $1: the edit did not change $3 (was the header reformatted?)"; status=1; return
    fi
  fi
  out=$("$py" "$here/enum_values.py" check "$tmp/include" "$cc" "$base" 2>&1)
  rc=$?
  case "$2:$rc" in
    fail:1) named="FAIL: $const " ;;
    pass:0) named=${3:+"added: $const "} ;;
    *) named="" ;;
  esac
  if [ -n "$named" ] && ! echo "$out" | grep -qF "$named"; then
    rc="$rc, not naming $const"
  fi
  case "$2:$rc" in
    pass:0 | fail:1) echo "ok: $1: the check says $2 as it should" ;;
    *) echo "FAIL: $1: want $2, the check exited $rc:"; echo "$out"; status=1 ;;
  esac
}

mutate "unchanged headers" pass "" ""
mutate "RSFD_EFILE renumbered" fail rotorsfd/status.h \
  's/\(RSFD_EFILE *= *\)-*[0-9][0-9]*/\1-99/'
mutate "SFDOPT_ECANCELLED renumbered" fail rotorsfd/sfdopt/status.h \
  's/\(SFDOPT_ECANCELLED *= *\)-*[0-9][0-9]*/\1-99/'
mutate "SFDOPT_STOPPED renumbered" fail rotorsfd/sfdopt/status.h \
  's/\(SFDOPT_STOPPED.*= *\)SFDOPT_ECANCELLED/\1-99/'
mutate "RSFD_NAME_MAX changed" fail rotorsfd/model.h \
  's/\(#define RSFD_NAME_MAX *\)[0-9][0-9]*/\164/'
mutate "RSFD_EFILE removed" fail rotorsfd/status.h '/^ *RSFD_EFILE *=/d'
mutate "RSFD_ABI_TEST_ADDED added, after RSFD_EFILE" pass rotorsfd/status.h \
  's/^\( *RSFD_EFILE *= *-*[0-9][0-9]*\),*/\1,\n  RSFD_ABI_TEST_ADDED = -1000,/'
exit $status
