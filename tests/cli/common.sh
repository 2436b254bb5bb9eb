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

# long_gnuplot PID: wait (up to 120 s) until a gnuplot under PID (a child, or
# a grandchild under popen's sh) has been running for 0.4 s — a figure that
# takes long, not one about to end by itself — and print its pid; nothing
# if PID ends (or is a zombie) first. One python polls /proc every 10 ms.
long_gnuplot() {
  "$PY" - "$1" <<'EOF'
import os, sys, time

def procs():
    info = {}
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                s = open("/proc/%s/stat" % d).read()
            except OSError:
                continue
            # pid (comm) state ppid ...: comm may hold spaces, split after the last ')'
            rest = s[s.rindex(")") + 2:].split()
            info[int(d)] = (s[s.index("(") + 1:s.rindex(")")], rest[0], int(rest[1]))
    return info

top, seen, end = int(sys.argv[1]), {}, time.time() + 120
while time.time() < end:
    info = procs()
    if top not in info or info[top][1] == "Z":
        break
    now = time.time()
    for p, (comm, state, ppid) in info.items():
        if comm != "gnuplot":
            continue
        q = ppid
        while q and q != top and q in info:
            q = info[q][2]
        if q == top:
            seen.setdefault(p, now)
            if now - seen[p] >= 0.4:
                print(p)
                sys.exit(0)
    time.sleep(0.01)
EOF
}
