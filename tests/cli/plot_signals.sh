#!/bin/sh
# `rotorsfd simulate --plot` stopped by a signal while gnuplot draws: no
# gnuplot left running, no empty or half-written PNG, no temporary file;
# the program ends by the signal (docs/cli.md, "Signals"). The gnuplot is a
# stand-in on PATH that starts the PNG and then takes a minute, so that the
# signal always finds it drawing (the real one draws these figures in well
# under a second since they plot at most 20 revolutions; tests/cli/run.sh
# draws with it); so it runs without gnuplot installed too.
#   sh tests/cli/plot_signals.sh BUILD/examples/rotorsfd
set -u
BIN=${1:?usage: plot_signals.sh PATH_TO_rotorsfd}
if [ -x /usr/bin/python3 ]; then PY=/usr/bin/python3; else PY=python3; fi
TMP=$(mktemp -d "${TMPDIR:-/tmp}/rotorsfd-plotsig.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT HUP INT TERM
FAILS=0
PASSES=0
pass() { PASSES=$((PASSES + 1)); }
fail() { echo "FAIL: $*" >&2; FAILS=$((FAILS + 1)); }

# shellcheck source=tests/cli/common.sh
. "$(dirname "$0")/common.sh"

# the stand-in: its commands on stdin (cd 'DIR', rsfd_png = 'NAME', load ...)
mkdir "$TMP/bin"
cat >"$TMP/bin/gnuplot" <<'EOF'
#!/bin/sh
if [ "${1:-}" = "--version" ]; then echo "gnuplot 5.4 patchlevel 4 (stand-in)"; exit 0; fi
while IFS= read -r line; do
  case $line in
    "cd '"*) dir=${line#cd \'}; dir=${dir%\'} ;;
    "rsfd_png = '"*) png=${line#rsfd_png = \'}; png=${png%\'} ;;
  esac
done
printf '\211PNG half' >"$dir/$png"
sleep 60
EOF
chmod +x "$TMP/bin/gnuplot"
PATH="$TMP/bin:$PATH"
export PATH

# stop SIGNAL: start a long --plot, send SIGNAL once gnuplot runs, check
for sig in TERM INT HUP; do
  out="$TMP/$sig"
  # a background job of a shell without job control ignores SIGINT: give
  # the program the default disposition, as a terminal's Ctrl-C finds it
  "$PY" -c 'import os, signal, sys
signal.signal(signal.SIGINT, signal.SIG_DFL)
os.execv(sys.argv[1], sys.argv[1:])' "$BIN" simulate --plot "$out" --transient-revs 2 \
    --record-revs 2000 --steps-per-rev 64 --quiet >"$TMP/out" 2>"$TMP/err" &
  pid=$!
  # phase.png's gnuplot, which takes seconds on this record (spectrum.png's
  # would end by itself before the check)
  gp=$(long_gnuplot $pid)
  if [ -z "$gp" ]; then
    wait $pid
    fail "SIG$sig: gnuplot never seen running (status $?): $(cat "$TMP/err")"
    continue
  fi
  kill -$sig $pid
  wait $pid
  RC=$?
  case $sig in TERM) want=143 ;; INT) want=130 ;; *) want=129 ;; esac
  sleep 0.2
  if kill -0 "$gp" 2>/dev/null; then
    fail "SIG$sig: gnuplot (pid $gp) still runs after its parent ended"
    kill -9 "$gp" 2>/dev/null
  else pass; fi
  [ $RC -eq $want ] && pass || fail "SIG$sig: status $RC, want $want"
  bad=$(find "$out" \( -name '*.png' -size 0 \) -o -name '.*tmp-*' | head -n 3)
  [ -z "$bad" ] && pass || fail "SIG$sig: left $bad"
  grep -q "stopped by" "$TMP/err" && pass || fail "SIG$sig: no message: $(cat "$TMP/err")"
done

echo "plot signals: $PASSES passed, $FAILS failed"
[ "$FAILS" -eq 0 ]
