#!/usr/bin/env python3
"""Numbers of validation/motion_released.sh from the runs' history.csv.

wigley DIR: the released Wigley's sinkage (+ down) and trim (+ bow down) over the last L/U
            (mean and peak-to-peak), the hull's net vertical force and pitch moment there, and
            the towed run's vertical force and pitch moment at the rest attitude over its last
            100 steps (the loads the free hull sheds by sinking and trimming).
iacc DIR:   how far an IACC run got (a grid failure or flow blow-up ends it early): the time
            reached, the heel and trim extremes and the sinkage at the end; released in pitch, the
            last L/U as for the Wigley. Draws docs/images/iacc-released-history.png (trim and
            sinkage) or iacc-forced-roll-history.png (heel, sinkage and roll moment) against t U/L.
"""
import csv
import json
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

IMAGES = pathlib.Path(__file__).resolve().parent.parent / "docs" / "images"


def rows(path):
    with open(path) as f:
        lines = [l for l in f if not l.startswith("#")]
    return list(csv.DictReader(lines))


def wigley(root):
    released = rows(f"{root}/wigley-fn0316-released/history.csv")
    session = json.load(open(f"{root}/wigley-fn0316-released/session.json"))
    L = session["hull"]["reference_length_m"]
    U = session["procedure"]["froude_number"] * math.sqrt(9.80665 * L)
    t_end = float(released[-1]["time_s"])
    window = [r for r in released if float(r["time_s"]) >= t_end - L / U]
    z0 = float(released[0]["z_m"])
    sink = [z0 - float(r["z_m"]) for r in window]
    trim = [float(r["trim_deg"]) for r in window]
    fz = [float(r["hull_hydrostatic_Fz_n"]) + float(r["hull_hydrodynamic_Fz_n"]) + float(r["gravity_Fz_n"]) for r in window]
    my = [float(r["hull_hydrostatic_My_nm"]) + float(r["hull_hydrodynamic_My_nm"]) for r in window]
    mean = lambda v: sum(v) / len(v)
    print(f"released Wigley, Fn {session['procedure']['froude_number']}, t = {t_end:.3f} s "
          f"({t_end * U / L:.2f} L/U), last L/U:")
    print(f"  sinkage {mean(sink) * 1e3:.3f} mm = {mean(sink) / L:.5f} L (peak-to-peak {(max(sink) - min(sink)) / L:.5f} L)")
    print(f"  trim    {mean(trim):.4f} deg (peak-to-peak {max(trim) - min(trim):.4f} deg), + bow down")
    print(f"  net vertical force {mean(fz):.3f} N, pitch moment {mean(my):.4f} N m "
          f"(weight {-float(released[0]['gravity_Fz_n']):.2f} N)")
    towed = rows(f"{root}/wigley-fn0316-coarse/history.csv")
    last = towed[-100:]
    print(f"towed at the rest attitude, steps {last[0]['step']}-{last[-1]['step']} (t = {float(last[-1]['time']):.3f} L/U): "
          f"Fz {mean([float(r['Fz_N']) for r in last]):.3f} N, My {mean([float(r['My_Nm']) for r in last]):.4f} N m; "
          f"at rest (step 1) Fz {float(towed[0]['Fz_N']):.3f} N")


def iacc(root):
    h = rows(f"{root}/history.csv")
    session = json.load(open(f"{root}/session.json"))
    heel = [float(r["heel_deg"]) for r in h]
    trim = [float(r["trim_deg"]) for r in h]
    t = float(h[-1]["time_s"])
    print(f"{root}: t = {t:.3f} s of {session['procedure']['duration_s']} s, heel {min(heel):.2f} to "
          f"{max(heel):.2f} deg, trim {min(trim):.3f} to {max(trim):.3f} deg, sinkage at the end "
          f"{float(h[0]['z_m']) - float(h[-1]['z_m']):.4f} m")
    L = session["hull"]["reference_length_m"]
    U = session["procedure"]["froude_number"] * math.sqrt(9.80665 * L)
    pitch = session["procedure"]["dofs"].get("pitch", {})
    released = pitch.get("mode") in ("free", "damped")
    plot(h, L / U, released, pitch.get("released_at_s", 0.0))
    if released:
        # Released: sinkage (+ down) and trim (+ bow down) over the last L/U, and the net loads there.
        window = [r for r in h if float(r["time_s"]) >= t - L / U]
        z0 = float(h[0]["z_m"])
        sink = [z0 - float(r["z_m"]) for r in window]
        trim = [float(r["trim_deg"]) for r in window]
        fz = [sum(float(r[f"{p}_Fz_n"]) for p in ("hull_hydrostatic", "hull_hydrodynamic", "gravity")) for r in window]
        my = [float(r["hull_hydrostatic_My_nm"]) + float(r["hull_hydrodynamic_My_nm"]) for r in window]
        mean = lambda v: sum(v) / len(v)
        print(f"  last L/U ({t * U / L - 1:.2f}-{t * U / L:.2f} L/U): sinkage {mean(sink):.4f} m "
              f"(peak-to-peak {max(sink) - min(sink):.4f} m), trim {mean(trim):.3f} deg "
              f"(peak-to-peak {max(trim) - min(trim):.3f} deg, + bow down); net vertical force {mean(fz):.0f} N, "
              f"pitch moment {mean(my):.0f} N m (weight {-float(h[0]['gravity_Fz_n']):.0f} N)")


def plot(h, lu, released, release_s):
    t = [float(r["time_s"]) / lu for r in h]
    z0 = float(h[0]["z_m"])
    sink = [z0 - float(r["z_m"]) for r in h]
    panels = [("trim (deg, + bow down)", [float(r["trim_deg"]) for r in h])] if released else [
        ("heel (deg, + starboard down)", [float(r["heel_deg"]) for r in h]),
        ("hull roll moment about the CG (kN m)",
         [1e-3 * (float(r["hull_hydrostatic_Mx_nm"]) + float(r["hull_hydrodynamic_Mx_nm"])) for r in h])]
    panels.append(("sinkage of the CG (m, + down)", sink))
    fig, axes = plt.subplots(len(panels), 1, figsize=(7, 2.2 * len(panels)), sharex=True)
    for ax, (label, v) in zip(axes, panels):
        ax.plot(t, v, lw=1)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(alpha=0.3)
        if released and release_s > 0:
            ax.axvline(release_s / lu, color="k", ls=":", lw=0.8)
    axes[-1].set_xlabel("t U / L")
    axes[0].set_title("IACC, CFD hull forces, 30 x 12 x 16 cells: " +
                      ("pitch released (dotted), heave free" if released else "forced roll, heave free"), fontsize=9)
    fig.tight_layout()
    fig.savefig(IMAGES / ("iacc-released-history.png" if released else "iacc-forced-roll-history.png"), dpi=110)


if __name__ == "__main__":
    {"wigley": wigley, "iacc": iacc}[sys.argv[1]](sys.argv[2])
