# Helpers the CLI tests share (sourced by run.sh, study.sh, plot_signals.sh);
# they need $PY, a python3.

# limited BYTES PROGRAM ARGS...: run PROGRAM with writes past BYTES bytes of
# a file failing (RLIMIT_FSIZE, SIGXFSZ ignored, so write() fails with
# EFBIG): a full disk, as root or not, without a file system of its own
limited() {
  "$PY" -c 'import os, resource, signal, sys
signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
resource.setrlimit(resource.RLIMIT_FSIZE, (int(sys.argv[1]), resource.getrlimit(resource.RLIMIT_FSIZE)[1]))
os.execv(sys.argv[2], sys.argv[2:])' "$@"
}

# gnuplot_children PID: the pids of PID's children named gnuplot (/proc)
gnuplot_children() {
  for stat in /proc/[0-9]*/stat; do
    { read -r line <"$stat"; } 2>/dev/null || continue
    case $line in *"(gnuplot)"*) ;; *) continue ;; esac
    # pid (comm) state ppid ...
    # shellcheck disable=SC2086
    set -- "$1" $line
    [ "$5" = "$1" ] && echo "$2"
    set -- "$1"
  done
}

# first_gnuplot PID: wait (up to 60 s) until PID runs gnuplot and print its
# pid; nothing if PID ended first
first_gnuplot() {
  i=0
  while [ $i -lt 1200 ] && kill -0 "$1" 2>/dev/null; do
    gp=$(gnuplot_children "$1" | head -n 1)
    if [ -n "$gp" ]; then echo "$gp"; return; fi
    sleep 0.05
    i=$((i + 1))
  done
}
