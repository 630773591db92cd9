#!/usr/bin/env bash
# What coulomb_friction.spring_frame: project changes in a triaxial test, against the
# default rotate, with realization controls: a single run of a 1,300-grain sample is one
# realization of a chaotic system, so each setting is also run at time-step safety factors
# 0.2999 / 0.2998 / 0.3001 (0.3 is the preset's; physically the same test).
#   bash bench/spring_frame_accuracy.sh [end_strain] [hydem]
# Needs the paper workflow's loose 1 MPa packing and its k = 0.25 seeding (results/paper).
# Runs the preset's triaxial command line at 1 thread, two runs at a time: clean sand at
# four safeties per setting, the hydrate sample at 0.3 (both settings) and 0.2999 (rotate);
# prints mean +- sd and the difference in standard errors (clean), one row per run (k = 0.25).
# bench/log.md ("The tangential spring's frame") has the numbers of a run to 15 %.
set -euo pipefail
cd "$(dirname "$0")/.."
END=${1:-0.15}
HYDEM=${2:-build/hydem}
PACK=results/paper/packing/loose_1MPa.h5
SEED=results/paper/seeding/loose_1MPa/k0.25.h5
for f in "$PACK" "$SEED"; do
  [ -f "$f" ] || { echo "spring_frame_accuracy: $f missing (run the paper workflow's packing and seeding)" >&2; exit 2; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
jobs_file="$tmp/jobs"
for frame in rotate project; do
  for s in 0.3 0.2999 0.2998 0.3001; do echo "clean $frame $s" >> "$jobs_file"; done
done
printf '%s\n' "hydrate rotate 0.3" "hydrate rotate 0.2999" "hydrate project 0.3" >> "$jobs_file"
run() {  # sample frame safety: the preset's command line (config/paper.yaml) + the frame
  local scene=triaxial.yaml state=$PACK extra=()
  if [ "$1" = hydrate ]; then
    scene=triaxial_hydrate.yaml state=$SEED
    extra=(--set materials.hydrate.friction=0.75 --set 'effects.mass_scaling={hydrate: 10}')
  fi
  "$HYDEM" triaxial --scene "config/scenes/$scene" --in "$state" --sigma3 1e6 --strain-rate 25 \
    --end-strain "$END" --record-every 0.001 --set "timestep.safety=$3" --set effects.local_damping.coefficient=0.7 \
    "${extra[@]}" --set "effects.coulomb_friction.spring_frame=$2" --threads 1 --quiet --overwrite \
    --out "$tmp/$1_$2_$3.h5" --series "$tmp/$1_$2_$3.csv" > "$tmp/$1_$2_$3.log" 2>&1
  echo "done: $1 $2 safety $3" >&2
}
export -f run
export HYDEM PACK SEED END tmp
xargs -P 2 -L 1 bash -c 'run "$@"' _ < "$jobs_file"
/usr/bin/python3 - "$tmp" <<'PY'
import statistics as st, sys
from pathlib import Path
sys.path.insert(0, "workflow/scripts")
import pandas as pd
from triaxial_metrics import metrics, q_at

def m(path):
    d = pd.read_csv(path)
    r = metrics(d)
    for e in (0.01, 0.05):
        r[f"q at {e:.0%}"] = q_at(d.eps_a.to_numpy(), d.q.to_numpy(), e)
    return r

tmp = Path(sys.argv[1])
keys = ["peak_q", "q at 1%", "q at 5%", "stiffness_E01", "phi_peak_deg", "max_dilatancy", "eps_v_end"]
runs = {f: [m(p) for p in sorted(tmp.glob(f"clean_{f}_*.csv"))] for f in ("rotate", "project")}
print("| clean, 1 MPa | rotate: mean ± sd | project: mean ± sd | project − rotate | in standard errors |")
print("|---|---|---|---|---|")
for k in keys:
    a, b = [r[k] for r in runs["rotate"]], [r[k] for r in runs["project"]]
    if any(v != v for v in a + b):  # NaN: the runs end before that strain
        print(f"| {k} | not reached | not reached | | |")
        continue
    se = (st.variance(a) / len(a) + st.variance(b) / len(b)) ** 0.5
    z = f"{(st.mean(b) - st.mean(a)) / se:+.1f}" if se > 0 else ""
    print(f"| {k} | {st.mean(a):.4g} ± {st.stdev(a):.2g} | {st.mean(b):.4g} ± {st.stdev(b):.2g} | "
          f"{100 * (st.mean(b) - st.mean(a)) / abs(st.mean(a)):+.1f} % | {z} |")
cols = {"rotate": "hydrate_rotate_0.3.csv", "rotate, safety 0.2999": "hydrate_rotate_0.2999.csv",
        "project": "hydrate_project_0.3.csv"}
h = {c: m(tmp / f) for c, f in cols.items()}
print("\n| k = 0.25, 1 MPa | " + " | ".join(cols) + " |\n|---|---|---|---|")
for k in keys:
    ref = h["rotate"][k]
    print(f"| {k} | {ref:.4g} | " + " | ".join(f"{h[c][k]:.4g} ({100 * (h[c][k] - ref) / abs(ref):+.1f} %)"
                                               for c in list(cols)[1:]) + " |")
PY
