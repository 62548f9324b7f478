#!/usr/bin/env bash
# Times `radbias estimate --method wls --prune --deg raw` against the NumPy
# yardstick (tools/yardstick/estimate_numpy.py) on ~20,000 plots of three
# radars (tools/yardstick/three-radar-20k.yaml, seed 1), each as a whole
# process, N runs each (default 5; `compare.sh N`), the two taking turns.
# Builds nothing: run from the root of the clone after the Release build
# into build/ (or set RADBIAS to the radbias of another build).
# Prints, median over the runs, each program's time per phase (CPU and wall,
# from its own --phases), start-up included, the whole process's (CPU from
# the kernel, wall from outside), the ratios (target: >= 30) and both
# estimates.
set -euo pipefail
cd "$(dirname "$0")/../.."
runs=${1:-5}
radbias=${RADBIAS:-./build/tools/radbias}   # RADBIAS=path/to/radbias for another build
numpy_py=tools/yardstick/estimate_numpy.py
python=/usr/bin/python3   # Debian's, with numpy and yaml
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

"$radbias" simulate --scenario tools/yardstick/three-radar-20k.yaml --seed 1 --out "$dir"
args=(--sites "$dir/sites.yaml" --plots "$dir/plots.csv")

# measure NAME.I CMD...: runs CMD once, stdout to NAME.json, its --phases
# (stderr) to NAME.I.phases, and the whole process's wall seconds (from
# outside: spawn to exit) and CPU seconds (user + system, from the kernel's
# rusage to the microsecond) to NAME.I.time.
measure() {
  local name=$1; shift
  "$python" -c '
import resource, subprocess, sys, time
out, err, record = sys.argv[1:4]
before = resource.getrusage(resource.RUSAGE_CHILDREN)
t0 = time.perf_counter()
with open(out, "w") as o, open(err, "w") as e:
    code = subprocess.call(sys.argv[4:], stdout=o, stderr=e)
wall = time.perf_counter() - t0
after = resource.getrusage(resource.RUSAGE_CHILDREN)
cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
open(record, "w").write(f"{wall} {cpu}\n")
sys.exit(code)
' "$dir/${name%.*}.json" "$dir/$name.phases" "$dir/$name.time" "$@"
}

# The two programs take turns, run after run: the speed of this kind of
# machine drifts by tens of per cent over minutes, and both medians should
# come from the same minutes.
for ((i = 0; i < runs; ++i)); do
  measure "radbias.$i" "$radbias" estimate --method wls --prune --deg raw --phases "${args[@]}"
  measure "numpy.$i" "$python" "$numpy_py" --phases "${args[@]}"
done

echo "plots: $(($(wc -l < "$dir/plots.csv") - 1)), median of $runs runs each, taking turns"
"$python" - "$dir" "$runs" <<'PY'
import json, math, statistics, sys
d, runs = sys.argv[1], int(sys.argv[2])

def load(name):
    """Per run: {phase: (cpu, wall)} and the whole process's (wall, cpu)."""
    out = []
    for i in range(runs):
        phases = {}
        for line in open(f"{d}/{name}.{i}.phases"):
            f = line.split()
            if len(f) == 4 and f[0] == "phase":
                phases[f[1]] = (float(f[2]), float(f[3]))
        wall, cpu = (float(v) for v in open(f"{d}/{name}.{i}.time").read().split())
        out.append((phases, wall, cpu))
    return out

# The rows side by side: radbias's synchronise is its tracks, pairing and
# linearisation in one pass; NumPy's start-up is the interpreter's own and
# its imports.
rows = [("start-up", ["start"], ["interpreter", "imports"]),
        ("read", ["read"], ["read"]),
        ("sync + linearise", ["synchronise"], ["sync", "linearise"]),
        ("prune", ["prune"], ["prune"]),
        ("solve", ["solve"], ["solve"]),
        ("write", ["write"], ["write"])]
cpp, npy = load("radbias"), load("numpy")

def med(values):
    return statistics.median(values)

def row_values(run, keys):
    phases, wall, cpu = run
    c = sum(phases[k][0] for k in keys)
    w = sum(phases[k][1] for k in keys if not math.isnan(phases[k][1]))
    return c, w

def table():
    print(f"{'phase':<18} {'radbias CPU ms':>14} {'wall ms':>9} {'NumPy CPU ms':>13} {'wall ms':>9}"
          f" {'CPU ratio':>9}")
    for label, ck, nk in rows:
        cc = med([row_values(r, ck)[0] for r in cpp])
        nc = med([row_values(r, nk)[0] for r in npy])
        if label == "start-up":
            # Its wall time: the whole process's less the other phases' (the
            # start before the first line of the program, and the exit).
            cw = med([r[1] - sum(row_values(r, k)[1] for _, k, _ in rows[1:]) for r in cpp])
            nw = med([r[1] - sum(row_values(r, k)[1] for _, _, k in rows[1:]) for r in npy])
            label = "start-up + exit"
        else:
            cw = med([row_values(r, ck)[1] for r in cpp])
            nw = med([row_values(r, nk)[1] for r in npy])
        ratio = f"{nc / cc:9.1f}" if cc > 0 else f"{'':>9}"
        print(f"{label:<18} {1e3 * cc:14.1f} {1e3 * cw:9.1f} {1e3 * nc:13.1f} {1e3 * nw:9.1f} {ratio}")
    ct, nt = med([r[2] for r in cpp]), med([r[2] for r in npy])
    cwt, nwt = med([r[1] for r in cpp]), med([r[1] for r in npy])
    print(f"{'whole process':<18} {1e3 * ct:14.1f} {1e3 * cwt:9.1f} {1e3 * nt:13.1f} {1e3 * nwt:9.1f}"
          f" {nt / ct:9.1f}")
    print(f"ratio NumPy / radbias, whole process: CPU {nt / ct:.1f}, wall {nwt / cwt:.1f} "
          f"(target >= 30)")
    print("(CPU of start-up: until the program's first line, and the imports; of the whole "
          "process: user + system from the kernel)")


table()
c, n = (json.load(open(f"{d}/{p}.json")) for p in ("radbias", "numpy"))
print(f"observations used / total: radbias {c['observations_used']} / {c['observations_total']}, "
      f"numpy {n['observations_used']} / {n['observations_total']}")
print(f"{'radar':>5} {'key':>20} {'radbias':>14} {'numpy':>14} {'diff %':>8}")
for rc, rn in zip(c["radars"], n["radars"]):
    for k in ("range_offset_m", "range_gain", "azimuth_offset_rad"):
        diff = 100.0 * (rn[k] - rc[k]) / abs(rc[k])
        print(f"{rc['id']:>5} {k:>20} {rc[k]:>14.6g} {rn[k]:>14.6g} {diff:>8.2f}")
PY
