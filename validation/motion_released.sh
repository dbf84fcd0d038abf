#!/usr/bin/env bash
# The coupled boat with the CFD hull forces (sailtank-cli run --hull-forces cfd, SailingYacht +
# CfdHullForces with the added-mass stabilisation of coupledStep):
#   wigley   resources/sessions/wigley-fn0316-coarse.json made a released run (below): the Wigley
#            accelerated from rest to Fn 0.316 over 4 s (2 L/U), heave and pitch free, 16 s ->
#            dynamic sinkage and trim (history.csv), against the towed session itself at the rest
#            attitude (the vertical force and pitch moment the free hull must shed). The yacht
#            model needs a keel and a rudder: 1 cm x 1 cm fins without profile drag (no load at
#            zero leeway). The towed session's 0.72 s ramp blows the body-driven flow up
#            (docs/validation.md).
#   iacc     resources/sessions/iacc-released-9kn.json (towed up to 9 kn over 20 s with heave free,
#            pitch released 2 L/U later, damped) and iacc-forced-roll-25.json (towed up to Fn 0.35, then rolled at 30 deg per
#            L/U to +25, -25 and back, heave free), on a GRID (default 30x12x16).
#   validation/motion_released.sh wigley|iacc [NIxNJxNK]
# For iacc, SAILTANK_RAMP_LU=R shortens the sessions' 20 s speed ramp to R L/U (the towed runs
# of validation/iacc_towed.sh use 1): the roll history then starts 0.5 L/U after the ramp, and
# the released run lasts SAILTANK_DURATION_LU (default 8) L/U. SAILTANK_SESSIONS picks one of them.
# Output in out/validation/motion/<case>/; the numbers: validation/motion_released.py. SAILTANK_CLI:
# another sailtank-cli binary (a copy, so that a rebuild does not change a long run).
set -euo pipefail
cd "$(dirname "$0")/.."
CASE=${1:?wigley or iacc}
GRID=${2:-30x12x16}
mkdir -p out/validation/motion
CLI=${SAILTANK_CLI:-build/bin/sailtank-cli}
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}
session_on_grid() {  # session grid [released] -> session file on that grid, hull path absolute
  python3 - "$1" "$2" "$PWD" "${3:-}" "${SAILTANK_RAMP_LU:-0}" "${SAILTANK_DURATION_LU:-8}" <<'PY'
import json, math, sys
name, grid, root, released, ramp_lu, duration_lu = sys.argv[1:]
ramp_lu, duration_lu = float(ramp_lu), float(duration_lu)
s = json.load(open(f"{root}/resources/sessions/{name}.json"))
if ramp_lu > 0:
    p = s["procedure"]
    L = s["hull"]["reference_length_m"]
    lu = L / (p["froude_number"] * math.sqrt(9.80665 * L))  # seconds per L/U
    shift = (ramp_lu + 0.5) * lu - p["speed_ramp_time_s"]
    for dof in p["dofs"].values():  # a release keeps its distance from the end of the ramp
        if "released_at_s" in dof:
            dof["released_at_s"] = round(dof["released_at_s"] + (ramp_lu * lu - p["speed_ramp_time_s"]), 4)
    p["speed_ramp_time_s"] = ramp_lu * lu
    roll = p["dofs"].get("roll", {})
    if roll.get("mode") == "forced":
        h = roll["forced"]
        h["time_s"] = [0.0] + [round(t + shift, 4) for t in h["time_s"][1:]]
        p["duration_s"] = round(h["time_s"][-1] + 0.5 * lu, 4)
    else:
        p["duration_s"] = round(duration_lu * lu, 4)
s.pop("view", None)
if "file" in s["hull"]:
    s["hull"]["file"] = f"{root}/hulls/{s['hull']['file']}"
ni, nj, nk = (int(v) for v in grid.split("x"))
s["numerics"]["grid"] = {"ni": ni, "nj": nj, "nk": nk}
if released:
    L = s["hull"]["reference_length_m"]
    s["mass"]["radii_of_gyration_m"] = [0.04 * L, 0.25 * L, 0.25 * L]
    fin = {"span_m": 0.01, "root_chord_m": 0.01, "tip_chord_m": 0.01, "sweep_deg": 0.0, "thickness_ratio": 0.1,
           "section": "NACA0012", "rake_deg": 0.0, "deflection_deg": 0.0,
           "lift_curve_slope_per_rad": 6.283185307179586, "stall_angle_deg": 15.0, "cd0": 0.0}
    s["appendages"] = {"keel": dict(fin, position_m=[0.0, 0.0, -0.25]),
                       "rudder": dict(fin, position_m=[-0.475 * L, 0.0, -0.25]),
                       "interaction": {"c1": 0.0, "c2": 0.0}}
    p = s["procedure"]
    p["type"] = "acceleration"
    p["speed_ramp_time_s"] = 4.0
    p["duration_s"] = 16.0
    p["dofs"]["heave"] = {"mode": "free"}
    p["dofs"]["pitch"] = {"mode": "free"}
print(json.dumps(s, indent=2))
PY
}
case $CASE in
wigley)
  for s in wigley-fn0316-released wigley-fn0316-coarse; do
    dir=out/validation/motion/wigley/$s
    mkdir -p "$dir"
    released=""
    steps=(--steps ${SAILTANK_TOWED_STEPS:-1200})
    [ $s = wigley-fn0316-released ] && released=1 && steps=()
    session_on_grid wigley-fn0316-coarse 30x12x16 $released > "$dir/session.json"
    $CLI run "$dir/session.json" --hull-forces cfd "${steps[@]}" --out "$dir" 2> "$dir/log.txt" || true
  done
  /usr/bin/python3 validation/motion_released.py wigley out/validation/motion/wigley ;;
iacc)
  for s in ${SAILTANK_SESSIONS:-iacc-released-9kn iacc-forced-roll-25}; do
    dir=out/validation/motion/iacc/$GRID/$s
    mkdir -p "$dir"
    session_on_grid $s "$GRID" > "$dir/session.json"
    $CLI run "$dir/session.json" --hull-forces cfd --out "$dir" 2> "$dir/log.txt" || true
    /usr/bin/python3 validation/motion_released.py iacc "$dir"  # Debian's python3-matplotlib
  done ;;
*) echo "validation/motion_released.sh: expected wigley or iacc, got '$CASE'" >&2; exit 2 ;;
esac
