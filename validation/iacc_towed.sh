#!/usr/bin/env bash
# The IACC-like yacht (hulls/iacc.hull, LWL 17.8 m) towed at 9 kn (Fn 0.35), fixed at the
# attitudes of resources/sessions/iacc-upright-9kn.json (upright) and iacc-heel21-leeway2.json
# (heel 21.3 deg, leeway 2 deg), through `sailtank-cli run --hull-forces cfd` until Ct is steady:
# side force and heeling / yawing moments in out/validation/iacc/<case>/summary.json.
#   validation/iacc_towed.sh [NIxNJxNK]   (default 30x12x16; the sessions' own grid is 45,000 cells)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
mkdir -p out/validation
cp build/bin/sailtank-cli out/validation/sailtank-cli-iacc
GRID=${1:-30x12x16}
MAX_STEPS=${SAILTANK_MAX_STEPS:-3000}
DURATION_LU=${SAILTANK_DURATION_LU:-0}  # > 0: stop at t U / L even if Ct is not steady yet
WINDOW=${SAILTANK_WINDOW_STEPS:-0}       # > 0: the steady window in steps instead of one L/U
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
p["speed_ramp_time_s"] = L / U  # one L/U
ni, nj, nk = (int(v) for v in grid.split("x"))
s["numerics"]["grid"] = {"ni": ni, "nj": nj, "nk": nk}
s["numerics"]["max_steps"] = steps
# Steady: Ct averaged over one L/U (or `window` steps) within 0.5 % of the L/U before.
s["numerics"]["steady_state"] = {"force_tolerance": 0.005}
s["numerics"]["steady_state"].update({"window_steps": window} if window > 0 else {"window_s": L / U})
if duration > 0:
    p["duration_s"] = duration * L / U
print(json.dumps(s, indent=2))
PY
  OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} out/validation/sailtank-cli-iacc run "$dir/session.json" --hull-forces cfd \
    --out "$dir" > "$dir/run.log" 2>&1 || echo "$case FAILED: $(tail -1 "$dir/run.log")"
  python3 - "$dir" <<'PY'
import csv, json, sys
d = sys.argv[1]
s = json.load(open(f"{d}/summary.json"))
print(f"{d}: last step: Ct {s['ct']:.5f} Cf {s['cf']:.5f} Cp {s['cp']:.5f}; side force Fy {s['fy_n']:.0f} N, "
      f"heeling Mx {s['mx_nm']:.0f} N m, yawing Mz {s['mz_nm']:.0f} N m, resistance {-s['fx_n']:.0f} N; "
      f"{s['steps']} steps, steady {s['converged']}")
# The loads averaged over the last L/U (each row held over its step), as the steady test averages Ct.
rows = list(csv.DictReader(open(f"{d}/history.csv")))
end = float(rows[-1]["time"])
keys = ["Ct", "Cf", "Cp", "Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"]
sums, span = dict.fromkeys(keys, 0.0), 0.0
for r in rows:
    if float(r["time"]) > end - 1.0:
        dt = float(r["dt"])
        span += dt
        for k in keys:
            sums[k] += dt * float(r[k])
mean = {k: v / span for k, v in sums.items()}
json.dump({"t_from": end - 1.0, "t_to": end, **mean}, open(f"{d}/last_lu_means.json", "w"), indent=1)
print(f"{d}: mean over t = {end - 1:.2f}-{end:.2f} L/U: Ct {mean['Ct']:.5f} Cf {mean['Cf']:.5f} Cp {mean['Cp']:.5f}; "
      f"Fx {mean['Fx_N']:.0f} N, side force Fy {mean['Fy_N']:.0f} N, Fz {mean['Fz_N']:.0f} N, heeling Mx "
      f"{mean['Mx_Nm']:.0f} N m, My {mean['My_Nm']:.0f} N m, yawing Mz {mean['Mz_Nm']:.0f} N m")
PY
}
run_case iacc-upright-9kn &
run_case iacc-heel21-leeway2 &
wait
python3 validation/iacc_towed.py "$GRID"
