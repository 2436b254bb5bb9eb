#!/bin/sh
# The main job: install what is missing, build rotorsfd, and run it.
#   1. the paper's optimisation study (docs/study.md) on the reference model:
#      `rotorsfd study` with the paper's settings, for the three chained fault
#      states (optimal LHS of 80 designs, simulations on all cores, RBF and
#      kriging surrogates, 10 validation designs, infill rounds of 10 designs
#      up to 80 while an objective's validation error is above 10%, SQP /
#      NSGA-II, verification), its report in out/study/ (report.md,
#      report.json, CSVs, figures);
#   2. one simulation of the reference model in each fault state (200 + 200
#      revolutions, RK4, 256 steps per revolution) with `rotorsfd simulate`,
#      its JSON result on stdout and the spectrum and phase-diagram figures
#      in out/<state>/;
#   3. the example programs: the study pipeline from C, the force models at
#      the reference defaults, a host code's own RK4 integration through the
#      library's forces, and the SFD quadrature error table of docs/model.md;
#   4. the benchmarks, as JSON: the study and its parts, its simulations at
#      their default accuracy against the paper's fixed settings, force evaluation and
#      the reference simulation, then libsfdopt's optimal Latin hypercube, RBF
#      surrogate (up to 2,000 points), NSGA-II and SQP (their peers:
#      examples/peers/*-compare.sh), kriging (up to 200 points), the
#      adaptive infill's and the study's infill rounds' quick comparisons with
#      fixed hypercubes.
#   sh examples/run-main.sh          build dir: ./build (or $RSFD_BUILD_DIR),
#                                    outputs: ./out (or $RSFD_OUT_DIR)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${RSFD_BUILD_DIR:-$root/build}
out=${RSFD_OUT_DIR:-$root/out}
# One OpenBLAS thread unless the caller chose otherwise, for the benchmarks
# of step 4, whose figures in docs/benchmarks.md were measured so (their
# larger RBF fits use OpenBLAS's threads). Not for the results: they are the
# same on any OPENBLAS_NUM_THREADS (docs/api-conventions.md, "Random numbers
# and reproducibility").
OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}
export OPENBLAS_NUM_THREADS
sh "$root/cmake/install-deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j "$(nproc)" >/dev/null
"$build/examples/rotorsfd" study --out "$out/study"
echo
for state in normal misalignment misalignment-rubbing; do
  "$build/examples/rotorsfd" simulate --state "$state" --json --plot "$out/$state"
done
echo "figures: $out/<state>/spectrum.png, phase.png"
echo
"$build/examples/study_example" 16 4
echo
"$build/examples/forces"
echo
"$build/examples/host_integrator"
echo
"$build/examples/host_odeiv2"
echo
"$build/examples/sfd_quadrature_error"
echo
"$build/examples/bench_study"
echo
# the study's simulations at their default accuracy against the paper's
# fixed settings, on every design both simulate (RBF surrogates: 10 s)
"$build/examples/bench_study_settings" --no-kriging
echo
"$build/examples/bench_forces"
echo
"$build/examples/bench_simulate"
for bench in sfdopt_bench_lhs "sfdopt_bench_rbf --quick" sfdopt_bench_nsga2 sfdopt_bench_sqp \
  "sfdopt_bench_gp --quick" "sfdopt_bench_infill --quick" "sfdopt_bench_study_infill --quick"; do
  echo
  # shellcheck disable=SC2086
  "$build/examples/"$bench
done
