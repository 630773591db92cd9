#!/usr/bin/env bash
# Cross-code check (for comparison only, never a hydem dependency): the same seeded
# sample through `hydem triaxial` and through YADE (Debian's yade, installed if missing),
# with the same materials, Hertz-Mindlin, local damping, hydrate mass scaling, time
# step, strain rate and sigma3 servo. hydem also runs each case with two other neighbor
# skins: a skin changes only the steps at which lists are rebuilt, i.e. rounding-level
# perturbations, so the spread of those runs is the sample's own noise floor against
# which a code-to-code difference is read. Writes results/cross_check_yade/ and
# regenerates docs/cross-code-yade.md.
#   bash tools/cross_check_yade.sh            # clean, delta = 0, delta = 0.75 to 5 %
#   END_STRAIN=0.02 CASES="d0.75" bash tools/cross_check_yade.sh
set -euo pipefail
cd "$(dirname "$0")/.."
END_STRAIN=${END_STRAIN:-0.05}
CASES=${CASES:-"d0.75 clean d0"}
K=${K:-0.2}
SETTLE_STEPS=${SETTLE_STEPS:-10000}
SKINS=${SKINS:-"0.3 0.4 0.6 0.7"}  # extra hydem runs per case (the scene's own skin is 0.5)
DAMPING=0.2
RATE=50
OUT=results/cross_check_yade
if ! command -v yade >/dev/null; then
  echo "cross-check: installing Debian's yade (comparison only)"
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; else SUDO=; fi
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends yade
fi
bash tools/setup-debian.sh
bash tools/build.sh
hydem=build/hydem
mkdir -p "$OUT"
# The sample: the shipped YADE packing (YADE's own equilibrium at ~1 MPa), seeded by hydem.
$hydem import data/sand1300_loose.txt --out "$OUT/clean.h5" --overwrite >"$OUT/prepare.log"
$hydem seed --in "$OUT/clean.h5" --k "$K" --out "$OUT/k$K.h5" --overwrite >>"$OUT/prepare.log"
# Both codes step with hydem's Rayleigh step of this scene (the hydrates' mass x100 leaves it to the sand).
$hydem run --scene tools/yade/settle.yaml --in "$OUT/k$K.h5" --out "$OUT/dt_probe.h5" --steps 1 --overwrite --quiet
dt=$(/usr/bin/python3 -c "import h5py,sys; print(repr(float(h5py.File(sys.argv[1])['/'].attrs['dt'])))" "$OUT/dt_probe.h5")
rm -f "$OUT/dt_probe.h5"

state_of() { [ "$1" = clean ] && echo "$OUT/clean.h5" || echo "$OUT/k$K.h5"; }
friction_of() { [ "$1" = clean ] && echo 0.75 || echo "${1#d}"; }

run_hydem() {  # case [skin]: files hydem.* for the scene's skin, hydem_skin<S>.* for another
  local c=$1 skin=${2:-} d; d="$OUT/$c"; mkdir -p "$d"
  local name=hydem${skin:+_skin$skin}
  local set=(--set "materials.hydrate.friction=$(friction_of "$c")" --set "effects.local_damping.coefficient=$DAMPING"
             --set "timestep={method: fixed, dt: $dt}")
  [ -n "$skin" ] && set+=(--set "effects.neighbor_list.skin=$skin")
  local t0=$SECONDS
  $hydem run --scene tools/yade/settle.yaml --in "$(state_of "$c")" --out "$d/${name}_settled.h5" \
    --steps "$SETTLE_STEPS" --overwrite --quiet --threads 1 "${set[@]}" >"$d/$name.log" 2>&1
  $hydem triaxial --scene config/scenes/triaxial_hydrate_massscaled.yaml --in "$d/${name}_settled.h5" \
    --out "$d/${name}_final.h5" --series "$d/$name.csv" --sigma3 1e6 --strain-rate "$RATE" \
    --end-strain "$END_STRAIN" --record-every 0.001 --checkpoint-every 1 --overwrite --threads 1 "${set[@]}" \
    >>"$d/$name.log" 2>&1
  echo "$((SECONDS - t0))" >"$d/$name.seconds"
  echo "cross-check: hydem $c ${skin:+(skin $skin) }done ($((SECONDS - t0)) s)"
}

run_yade() {  # case
  local c=$1 d; d="$OUT/$c"; mkdir -p "$d"
  cat >"$d/yade_job.json" <<JSON
{"state": "$(state_of "$c")", "series": "$d/yade.csv",
 "materials": {"sand": {"shear_modulus": 3.0e10, "poisson": 0.27, "density": 2600, "friction": 0.75},
               "hydrate": {"shear_modulus": 3.3e9, "poisson": 0.317, "density": 900, "friction": $(friction_of "$c")}},
 "mass_scaling": {"hydrate": 100}, "dt": $dt, "damping": $DAMPING, "gain": 0.2,
 "max_strain_rate": 10.0, "shear_max_strain_rate": $((10 * RATE)).0, "sigma3": 1.0e6,
 "strain_rate": $RATE.0, "settle_steps": $SETTLE_STEPS, "end_strain": $END_STRAIN, "record_every": 0.001,
 "stiffness_every": 500, "verlet_dist": 1.0e-5}
JSON
  local t0=$SECONDS
  HYDEM_YADE_JOB="$d/yade_job.json" yade -n -x tools/yade/triaxial_yade.py >"$d/yade.log" 2>&1
  echo "$((SECONDS - t0))" >"$d/yade.seconds"
  echo "cross-check: yade $c done ($((SECONDS - t0)) s)"
}

# How YADE combines the two materials at one sand-hydrate contact, against hydem's closed form.
run_yade_probe() {
  cat >"$OUT/probe_job.json" <<JSON
{"probe": "$OUT/contact_probe.txt",
 "materials": {"sand": {"shear_modulus": 3.0e10, "poisson": 0.27, "density": 2600},
               "hydrate": {"shear_modulus": 3.3e9, "poisson": 0.317, "density": 900}}}
JSON
  HYDEM_YADE_JOB="$OUT/probe_job.json" yade -n -x tools/yade/contact_probe.py >"$OUT/contact_probe.log" 2>&1
}
run_yade_probe

# hydem's runs on one core, YADE's on the other (hydem's are the shorter: its noise-floor
# runs fit beside YADE's).
( for c in $CASES; do run_hydem "$c"; done
  for c in $CASES; do for s in $SKINS; do run_hydem "$c" "$s"; done; done ) &
hydem_jobs=$!
for c in $CASES; do run_yade "$c"; done
wait "$hydem_jobs"
/usr/bin/python3 tools/yade/cross_check_report.py "$OUT" --k "$K" --damping "$DAMPING" --rate "$RATE" \
  --settle-steps "$SETTLE_STEPS" --dt "$dt" --skins $SKINS >docs/cross-code-yade.md
echo "cross-check: docs/cross-code-yade.md written"
