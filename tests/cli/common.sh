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

# gnuplot_children PID: the pids of PID's descendants named gnuplot (/proc;
# a popen'ed gnuplot is a grandchild, under sh)
gnuplot_children() {
  "$PY" - "$1" <<'EOF'
import os, sys
parent, comm = {}, {}
for d in os.listdir("/proc"):
    if not d.isdigit():
        continue
    try:
        s = open("/proc/%s/stat" % d).read()
    except OSError:
        continue
    # pid (comm) state ppid ...: comm may hold spaces, so split after the last ')'
    comm[int(d)] = s[s.index("(") + 1:s.rindex(")")]
    parent[int(d)] = int(s[s.rindex(")") + 2:].split()[1])
top = int(sys.argv[1])
for p in comm:
    if comm[p] != "gnuplot":
        continue
    q = parent.get(p)
    while q and q != top:
        q = parent.get(q)
    if q == top:
        print(p)
EOF
}

# first_gnuplot PID [SKIP]: wait (up to 60 s) until PID runs a gnuplot other
# than pid SKIP and print its pid; nothing if PID ended first
first_gnuplot() {
  i=0
  while [ $i -lt 3000 ] && kill -0 "$1" 2>/dev/null; do
    gp=$(gnuplot_children "$1" | grep -v -x -e "${2:-none}" | head -n 1)
    if [ -n "$gp" ]; then echo "$gp"; return; fi
    sleep 0.02
    i=$((i + 1))
  done
}
