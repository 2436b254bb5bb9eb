#!/bin/sh
# check_exports.sh LIB PREFIX NODE [LIB PREFIX NODE ...]
# Every dynamic symbol a library defines carries its prefix and the default
# version NODE of its linker version script (name@@NODE, as readelf prints
# it), apart from NODE's own definition; none is unversioned or in another
# node. Its SONAME is lib*.so.0.
set -eu
status=0
while [ $# -ge 3 ]; do
  lib=$1 prefix=$2 node=$3
  shift 3
  before=$status
  # readelf --dyn-syms -W: Num: Value Size Type Bind Vis Ndx Name[@[@]VERSION]
  syms=$(readelf --dyn-syms -W "$lib" | awk 'NF >= 8 && $1 ~ /^[0-9]+:$/ && $7 != "UND" { print $4, $7, $8 }')
  bad=$(echo "$syms" | awk -v p="$prefix" -v n="$node" '
    $3 == n && $2 == "ABS" { next }                     # the version node itself
    { name = $3; sub(/@.*/, "", name) }
    index(name, p) != 1 || $3 != name "@@" n { print "  " $3 " (" $1 ")" }')
  if [ -n "$bad" ]; then
    echo "FAIL: $lib defines symbols that are not ${prefix}*@@$node:"; echo "$bad"; status=1
  fi
  count=$(echo "$syms" | awk -v p="$prefix" '$1 == "FUNC" && index($3, p) == 1' | wc -l)
  if [ "$count" -lt 2 ]; then
    echo "FAIL: $lib exports only $count ${prefix}* functions"; status=1
  fi
  if ! echo "$syms" | awk -v n="$node" '$3 == n && $2 == "ABS" { found = 1 } END { exit !found }'; then
    echo "FAIL: $lib does not define the version node $node"; status=1
  fi
  soname=$(readelf -d "$lib" | sed -n 's/.*SONAME.*\[\(.*\)\]/\1/p')
  case "$soname" in
    lib*.so.0) ;;
    *) echo "FAIL: $lib has SONAME '$soname', want lib*.so.0"; status=1 ;;
  esac
  if [ "$status" = "$before" ]; then
    echo "ok: $lib: $count exported ${prefix}* functions, all @@$node, SONAME $soname"
  fi
done
if [ $# -ne 0 ]; then
  echo "usage: check_exports.sh LIB PREFIX NODE [LIB PREFIX NODE ...]"; status=1
fi
exit $status
