#!/usr/bin/env bash
# The IACC-like yacht (hulls/iacc.hull, LWL 17.8 m) towed at 9 kn (Fn 0.35), fixed at the
# attitudes of resources/sessions/iacc-upright-9kn.json (upright) and iacc-heel21-leeway2.json
# (heel 21.3 deg, leeway 2 deg), through `sailtank-cli run --hull-forces cfd` until Ct is steady:
# side force and heeling / yawing moments in out/validation/iacc/<grid>/<case>/summary.json, their
# means over the last window in last_window_means.json (validation/iacc_towed.py, which also plots).
#   validation/iacc_towed.sh [NIxNJxNK]   (default 30x12x16; the sessions' own grid is 45,000 cells)
#   SAILTANK_JOBS=1 runs the two cases one after the other instead of at once.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
mkdir -p out/validation
# Copied under a new name and renamed: a second sweep may start while the copy runs.
cp build/bin/sailtank-cli out/validation/sailtank-cli-iacc.$$ && mv -f out/validation/sailtank-cli-iacc.$$ out/validation/sailtank-cli-iacc
GRID=${1:-30x12x16}
MAX_STEPS=${SAILTANK_MAX_STEPS:-200000}
DURATION_LU=${SAILTANK_DURATION_LU:-0}  # > 0: stop at t U / L even if Ct is not steady yet
WINDOW=${SAILTANK_WINDOW_STEPS:-0}       # > 0: the steady window in steps instead of one T_m
run_case() {
  local case=$1
  local dir=out/validation/iacc/$GRID/$case
  mkdir -p "$dir"
  python3 - "$case" "$GRID" "$MAX_STEPS" "$PWD" "$DURATION_LU" "$WINDOW" > "$dir/session.json" <<'PY'
import json, math, sys
case, grid, steps, root, duration = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4], float(sys.argv[5])
window = int(sys.argv[6])
s = json.load(open(f"{root}/resources/sessions/{case}.json"))
s.pop("view", None)
s["hull"]["file"] = f"{root}/hulls/iacc.hull"
p = s["procedure"]
p["type"] = "towing"  # the attitude held as given: all six DOFs fixed
for dof in p["dofs"]:
    p["dofs"][dof] = {"mode": "fixed"}
L = s["hull"]["reference_length_m"]
U = 9.0 * 1852.0 / 3600.0
# The basin's fore-aft sloshing mode (outer radius R = 3 L, k R = 1.8412) swings the loads with
# the period T_m; a half-cosine start over 1.5 T_m does not excite it, and the steady test
# averages Ct over windows of one T_m (docs/validation.md, "The basin's level and sloshing modes").
sloshing = 2.0 * math.pi * (U / math.sqrt(9.80665 * L)) * math.sqrt(3.0 / 1.8412) * L / U
p["speed_ramp_time_s"] = 1.5 * sloshing
ni, nj, nk = (int(v) for v in grid.split("x"))
s["numerics"]["grid"] = {"ni": ni, "nj": nj, "nk": nk}
s["numerics"]["max_steps"] = steps
# Steady: Ct averaged over one T_m (or `window` steps) within 0.5 % of the window before.
s["numerics"]["steady_state"] = {"force_tolerance": 0.005}
s["numerics"]["steady_state"].update({"window_steps": window} if window > 0 else {"window_s": sloshing})
if duration > 0:
    p["duration_s"] = duration * L / U
print(json.dumps(s, indent=2))
PY
  OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} out/validation/sailtank-cli-iacc run "$dir/session.json" --hull-forces cfd \
    --out "$dir" > "$dir/run.log" 2>&1 || echo "$case FAILED: $(tail -1 "$dir/run.log")"
}
if [ "${SAILTANK_JOBS:-2}" -gt 1 ]; then
  run_case iacc-upright-9kn &
  run_case iacc-heel21-leeway2 &
  wait
else
  run_case iacc-upright-9kn
  run_case iacc-heel21-leeway2
fi
/usr/bin/python3 validation/iacc_towed.py "$GRID"  # Debian's python3-matplotlib
