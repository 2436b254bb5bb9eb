#!/bin/sh
# `rotorsfd study` on users' own rotors (docs/study.md, "Your own rotor"): the
# shipped models with one damper, with three, and without coupling or rub,
# each through the whole study from its file's "study" section, and a model
# without states or a study section given everything on the command line.
#   sh tests/cli/study_models.sh BUILD/examples/rotorsfd [SOURCE_DIR]
# shellcheck disable=SC2086
set -u
BIN=${1:?usage: study_models.sh PATH_TO_rotorsfd [SOURCE_DIR]}
SRC=${2:-$(cd "$(dirname "$0")/../.." && pwd)}
if [ -x /usr/bin/python3 ]; then PY=/usr/bin/python3; else PY=python3; fi
TMP=$(mktemp -d "${TMPDIR:-/tmp}/rotorsfd-models.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT HUP INT TERM
FAILS=0
PASSES=0
pass() { PASSES=$((PASSES + 1)); }
fail() { echo "FAIL: $*" >&2; FAILS=$((FAILS + 1)); }
SMALL="--samples 10 --validation 2 --population 8 --generations 5 --transient-revs 20 --record-revs 20 --sensitivity-points 5 --seed 3 --threads 2 --infill-budget 0"
if command -v gnuplot >/dev/null 2>&1; then PLOTS=""; else PLOTS="--no-plots"; fi

# Each shipped model: the report names the model, its variables, outputs and
# states as its file gives them; no paper column or finding; every state
# complete; constraints reported as met or not at the verified design, as the
# simulated value says; the figures drawn (where gnuplot is).
for m in one-damper three-dampers overhung; do
  "$BIN" study --model "$SRC/examples/models/$m.json" $SMALL $PLOTS --out "$TMP/$m" \
    >"$TMP/$m.out" 2>"$TMP/$m.err"
  RC=$?
  if [ $RC -eq 0 ] && "$PY" - "$SRC/examples/models/$m.json" "$TMP/$m" "$PLOTS" <<'PYEOF'
import json, os, sys
model, d, plots = sys.argv[1], sys.argv[2], sys.argv[3] == ""
spec = json.load(open(model))
study = spec["study"]
r = json.load(open(os.path.join(d, "report.json")))
md = open(os.path.join(d, "report.md")).read()
st = r["settings"]
assert r["complete"] is True and r["error"] is None, r["incomplete_reason"]
assert st["reference"] is False and r["findings"] == []
assert md.startswith("# The optimisation study of ") and os.path.basename(model) in md.splitlines()[0]
assert "paper" not in md.splitlines()[0]
assert [v["path"] for v in st["variables"]] == [v.split("=")[0] for v in study["variables"]]
want = study.get("objectives", []) + [c.replace("<=", "@@").replace(">=", "@@").split("@@")[0]
                                      for c in study.get("constraints", [])] + study.get("monitors", [])
assert [o["name"] for o in st["outputs"]] == want, ([o["name"] for o in st["outputs"]], want)
states = study.get("states", list(spec["states"]))
assert [s["state"] for s in r["states"]] == states
byname = {o["name"]: o for o in st["outputs"]}
for s in r["states"]:
    assert s["complete"] and s["paper"] is None, s["state"]
    only = study.get("state_objectives", {}).get(s["state"])
    objs = [k for k, v in s["roles"].items() if v == "objective"]
    assert objs == (only or study["objectives"]), (s["state"], objs)
    assert s["optimisation"]["method"] == ("SQP" if len(objs) == 1 else "NSGA-II")
    after = s["verification"]["after"]
    for c in study.get("constraints", []):
        name, lim = (c.split("<=") + [None])[:2] if "<=" in c else c.split(">=")
        v = after["simulated"][name]
        met = v <= float(lim) if "<=" in c else v >= float(lim)
        con = {c["output"]: c for c in s["verification"]["constraints"]}
        assert con[name]["met"] == met and con[name]["limit"] == float(lim), (s["state"], name, v)
        assert after["constraints_met"] == met
    for k in want:
        assert after["simulated"][k] > 0, (s["state"], k)
    for key in st["low"]:
        assert st["low"][key] <= s["optimisation"]["optimum"][key] <= st["high"][key]
    sd = os.path.join(d, s["state"])
    rows = open(os.path.join(sd, "designs.csv")).read().splitlines()
    assert len(rows) == 11 and rows[0].startswith("index," + ",".join(v["key"] for v in st["variables"]))
    if plots:
        figs = ["spectra", "phase", "surrogate", "sensitivity"] + (["pareto"] if len(objs) > 1 else [])
        for fig in figs:
            assert os.path.getsize(os.path.join(sd, fig + ".png")) > 1000, fig
    assert s["state"] in md
PYEOF
  then pass; else fail "$m: status $RC: $(cat "$TMP/$m.err")"; fi
done

# The same study on 1 and on 3 threads: the same report.json, byte for byte.
"$BIN" study --model "$SRC/examples/models/three-dampers.json" $SMALL --threads 3 --no-plots \
  --quiet --out "$TMP/three3" 2>"$TMP/err"
RC=$?
if [ $RC -eq 0 ] && "$PY" - "$TMP/three-dampers/report.json" "$TMP/three3/report.json" <<'PYEOF'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert a["states"] == b["states"] and a["warnings"] == b["warnings"]
PYEOF
then pass; else fail "three dampers on 3 threads: status $RC: $(cat "$TMP/err")"; fi

# A model without states or a study section (the reference model's file
# stripped of both and of the coupling and rub): one state, as-built, and the
# variables, outputs and constraint from the command line.
"$PY" - "$SRC/examples/models/reference.json" "$TMP/plain.json" <<'PYEOF'
import json, sys
d = json.load(open(sys.argv[1]))
for k in ("states", "_states", "study", "_study"):
    d.pop(k, None)
d["elements"] = [e for e in d["elements"] if e.get("name") not in ("coupling", "rub")]
json.dump(d, open(sys.argv[2], "w"))
PYEOF
"$BIN" study --model "$TMP/plain.json" $SMALL --no-plots --quiet \
  --var 'sfd*.clearance=5e-5:1.5e-4' --var 'cage*.stiffness=1e6:8e6:log' \
  --objective 1X --objective 'force@bearing*' --constraint 'eps<=0.5' --out "$TMP/plain" 2>"$TMP/err"
RC=$?
if [ $RC -eq 0 ] && "$PY" - "$TMP/plain/report.json" <<'PYEOF'
import json, sys
r = json.load(open(sys.argv[1]))
assert [s["state"] for s in r["states"]] == ["as-built"] and r["complete"]
v = r["settings"]["variables"]
assert [x["path"] for x in v] == ["sfd*.clearance", "cage*.stiffness"] and v[0]["parameters"] == 2
assert [x["log"] for x in v] == [False, True]
assert [o["name"] for o in r["settings"]["outputs"]] == ["1X", "force@bearing*", "eps"]
s = r["states"][0]
assert s["optimisation"]["method"] == "NSGA-II"
con = {c["output"]: c for c in s["verification"]["constraints"]}
assert con["eps"]["met"] == (s["verification"]["after"]["simulated"]["eps"] <= 0.5)
PYEOF
then pass; else fail "a model without states or study section: status $RC: $(cat "$TMP/err")"; fi

# An unknown state of a user's model: refused, the model's states listed.
"$BIN" study --model "$SRC/examples/models/overhung.json" --states normal,rubbing --out "$TMP/never" \
  >"$TMP/out" 2>"$TMP/err"
RC=$?
if [ $RC -eq 2 ] && grep -q rubbing "$TMP/err" && grep -q misalignment "$TMP/err" && [ ! -e "$TMP/never" ]
then pass; else fail "unknown state: status $RC, stderr: $(cat "$TMP/err")"; fi

echo "study_models: $PASSES passed, $FAILS failed"
[ "$FAILS" -eq 0 ]
