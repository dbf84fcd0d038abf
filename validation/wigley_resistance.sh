#!/usr/bin/env bash
# The Wigley hull (L/B 10, B/T 1.6) towed fixed at Fn 0.25 ... 0.40, Re 1e6, hybrid turbulence,
# through `sailtank-cli run --hull-forces cfd`: one result folder per Froude number and grid in
# out/validation/wigley/<grid>/fn<Fn>/, and the double body (numerics.water_surface) in
# <grid>/double-body/; then validation/wigley_resistance.py tabulates Ct, Cf, Cp against ITTC-1957
# and Michell's wave resistance, the form factor and the wave resistance Ct - Ct_db, and draws
# docs/images/wigley-*.png.
#   validation/wigley_resistance.sh [GRID ...]   GRID = NIxNJxNK (default 40x16x20)
#   SAILTANK_FROUDE="0.25 0.316" SAILTANK_MAX_STEPS=3000 SAILTANK_DURATION_LU=4 SAILTANK_JOBS=2
#   SAILTANK_DOUBLE_BODY=0 SAILTANK_POLE_LAYERS=implicit to change the sweep (DURATION_LU: stop at
#   t U / L even if Ct is not steady yet; DOUBLE_BODY=0: no double-body run; POLE_LAYERS: the
#   session's numerics.pole_layers, the session's own when unset).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh >/dev/null
# A copy of the CLI, so that rebuilding during the sweep does not pull the binary from under it.
mkdir -p out/validation
# Copied under a new name and renamed: a second sweep may start while the copy runs.
cp build/bin/sailtank-cli out/validation/sailtank-cli.$$ && mv -f out/validation/sailtank-cli.$$ out/validation/sailtank-cli
CLI=out/validation/sailtank-cli
GRIDS=${*:-40x16x20}
FROUDE=${SAILTANK_FROUDE:-"0.25 0.267 0.289 0.316 0.35 0.40"}
MAX_STEPS=${SAILTANK_MAX_STEPS:-100000}
DURATION_LU=${SAILTANK_DURATION_LU:-0}
JOBS=${SAILTANK_JOBS:-2}
POLE_LAYERS=${SAILTANK_POLE_LAYERS:-}
run_one() {
  local grid=$1 fn=$2  # fn "double-body": the double body
  local dir=out/validation/wigley/$grid/fn$fn
  [ "$fn" = double-body ] && dir=out/validation/wigley/$grid/double-body
  mkdir -p "$dir"
  python3 - "$grid" "$fn" "$MAX_STEPS" "$DURATION_LU" "$POLE_LAYERS" > "$dir/session.json" <<'PY'
import json, math, sys
ni, nj, nk = (int(v) for v in sys.argv[1].split("x"))
pole_layers = sys.argv[5]
double_body = sys.argv[2] == "double-body"
fn, steps, duration = 0.316 if double_body else float(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
L = 4.0
s = json.load(open("resources/sessions/wigley-fn0316.json"))
s.pop("view", None)
s["procedure"]["froude_number"] = fn
lu = L / (fn * math.sqrt(9.80665 * L))  # one L / U [s]
# The basin's fore-aft sloshing mode (the first antisymmetric mode of a circular basin of the
# outer radius R = 3 L, k R = 1.8412) swings Ct with the period T_m; the carriage's half-cosine
# start over 1.5 T_m does not excite it (the spectrum of its acceleration is zero at
# omega T = 3 pi), and the steady test averages Ct over windows of one T_m (docs/validation.md).
# The double body has no surface to slosh (nor a Froude number but for the time scale): a start
# and windows of one L / U.
window = lu if double_body else 2.0 * math.pi * fn * math.sqrt(3.0 / 1.8412) * lu
if double_body:
    s["numerics"]["water_surface"] = "double_body"
s["procedure"]["speed_ramp_time_s"] = lu if double_body else 1.5 * window
s["numerics"]["grid"] = {"ni": ni, "nj": nj, "nk": nk}
s["numerics"]["max_steps"] = steps
if pole_layers:
    s["numerics"]["pole_layers"] = pole_layers
s["numerics"]["steady_state"] = {"force_tolerance": 0.005, "window_s": window}  # mean Ct within 0.5 % from one window to the next
if duration > 0:
    s["procedure"]["duration_s"] = duration * lu
print(json.dumps(s, indent=2))
PY
  OMP_NUM_THREADS=1 "$CLI" run "$dir/session.json" --hull-forces cfd --out "$dir" > "$dir/run.log" 2>&1 \
    && echo "Fn $fn on $grid: $(tail -1 "$dir/run.log")" || echo "Fn $fn on $grid FAILED: $(tail -1 "$dir/run.log")"
}
export -f run_one
export CLI MAX_STEPS DURATION_LU POLE_LAYERS
for grid in $GRIDS; do
  for fn in $FROUDE; do echo "$grid $fn"; done
  [ "${SAILTANK_DOUBLE_BODY:-1}" = 0 ] || echo "$grid double-body"
done | xargs -P "$JOBS" -n 2 bash -c 'run_one "$0" "$1"'
/usr/bin/python3 validation/wigley_resistance.py $GRIDS  # Debian's python3-matplotlib
