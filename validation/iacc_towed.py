#!/usr/bin/python3
"""Tabulates and plots the towed IACC runs of validation/iacc_towed.sh.

Reads out/validation/iacc/<grid>/<case>/ (session.json, summary.json, history.csv,
wave_profile.csv) for the upright and the heeled case, prints the loads averaged over the last
steady window (one period of the basin's sloshing mode, iacc_towed.sh), writes them to
<case>/last_window_means.json, and writes
  docs/images/iacc-towed-history.png   Ct with its means over each window, Fz, and the heeled
                                        case's side force Fy and yawing moment Mz against t U/L
  docs/images/iacc-wave-profile.png    h/L along the hull, both sides, both cases
  validation/iacc_towed.py [NIxNJxNK]  (default 30x12x16)"""
import csv
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

ROOT = Path(__file__).resolve().parent.parent
GRID = sys.argv[1] if len(sys.argv) > 1 else "30x12x16"
BASE = ROOT / "out" / "validation" / "iacc" / GRID
IMAGES = ROOT / "docs" / "images"
CASES = [("iacc-upright-9kn", "upright"), ("iacc-heel21-leeway2", "heel 21.3°, leeway 2°")]


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def window_lu(session):
    """The session's steady window in L/U."""
    fn = session["procedure"]["froude_number"]
    L = session["hull"]["reference_length_m"]
    return session["numerics"]["steady_state"]["window_s"] * fn * math.sqrt(9.80665 * L) / L


def window_means(history, key, window):
    """(t, mean) of `key` over consecutive windows counted back from the last row, each row held
    over its step; the first, partial window is left out."""
    end = float(history[-1]["time"])
    sums = {}
    for r in history:
        k = math.floor((end - float(r["time"])) / window)
        s = sums.setdefault(k, [0.0, 0.0])
        s[0] += float(r["dt"])
        s[1] += float(r["dt"]) * float(r[key])
    return [(end - (k + 0.5) * window, s[1] / s[0]) for k, s in sorted(sums.items(), reverse=True)
            if s[0] > 0.99 * window]


LOADS = ["Ct", "Cf", "Cp", "Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm"]


def report(case):
    """Prints and writes the loads averaged over the last window of one case."""
    d = BASE / case
    session = json.load(open(d / "session.json"))
    summary = json.load(open(d / "summary.json"))
    h = rows(d / "history.csv")
    window = window_lu(session)
    end = float(h[-1]["time"])
    mean = {k: window_means(h, k, window)[-1][1] for k in LOADS}
    json.dump({"t_from": end - window, "t_to": end, **mean}, open(d / "last_window_means.json", "w"), indent=1)
    print(f"{case}: {summary['steps']} steps to t = {end:.2f} L/U, steady {summary['converged']}; over the last "
          f"{window:.2f} L/U: Ct {mean['Ct']:.5f} Cf {mean['Cf']:.5f} Cp {mean['Cp']:.5f}; Fx {mean['Fx_N']:.0f} N, "
          f"side force Fy {mean['Fy_N']:.0f} N, Fz {mean['Fz_N']:.0f} N, heeling Mx {mean['Mx_Nm']:.0f} N m, "
          f"My {mean['My_Nm']:.0f} N m, yawing Mz {mean['Mz_Nm']:.0f} N m")
    return window


def main():
    IMAGES.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for case, label in CASES:
        window = report(case)
        h = rows(BASE / case / "history.csv")
        t = [float(r["time"]) for r in h]
        ax = axes[0][0]
        line, = ax.plot(t, [float(r["Ct"]) * 1e3 for r in h], lw=0.3, alpha=0.5)
        m = window_means(h, "Ct", window)
        ax.plot([a for a, _ in m], [b * 1e3 for _, b in m], "o-", color=line.get_color(), label=label + f": mean over each {window:.2f} L/U")
        axes[0][1].plot(t, [float(r["Fz_N"]) / 1e3 for r in h], lw=0.6, label=label)
        if "heel" in case:
            axes[1][0].plot(t, [float(r["Fy_N"]) for r in h], lw=0.3, color=line.get_color())
            m = window_means(h, "Fy_N", window)
            axes[1][0].plot([a for a, _ in m], [b for _, b in m], "o-", color="k", label=f"mean over each {window:.2f} L/U")
            axes[1][1].plot(t, [float(r["Mz_Nm"]) / 1e3 for r in h], lw=0.3, color=line.get_color())
            m = window_means(h, "Mz_Nm", window)
            axes[1][1].plot([a for a, _ in m], [b / 1e3 for _, b in m], "o-", color="k", label=f"mean over each {window:.2f} L/U")
    axes[0][0].set_ylim(3, 9)
    axes[0][0].set_ylabel("Ct × 1000")
    axes[0][1].set_ylabel("vertical hull force Fz [kN]")
    axes[1][0].set_ylabel("side force Fy [N] (heeled)")
    axes[1][1].set_ylabel("yawing moment Mz about the CG [kN m] (heeled)")
    for ax in axes.flat:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    for ax in axes[1]:
        ax.set_xlabel("t U / L")
    fig.suptitle(f"IACC-like yacht towed at 9 kn (Fn 0.35, Re 4e6), {GRID} cells, every DOF fixed")
    fig.tight_layout()
    fig.savefig(IMAGES / "iacc-towed-history.png", dpi=110)

    fig, ax = plt.subplots(figsize=(9, 4))
    for case, label in CASES:
        w = rows(BASE / case / "wave_profile.csv")
        x = [float(r["x_over_L"]) for r in w]
        ax.plot(x, [float(r["h_over_L_starboard"]) for r in w], "-", label=label + ", starboard")
        ax.plot(x, [float(r["h_over_L_port"]) for r in w], "--", label=label + ", port")
    ax.set_xlabel("x / L from the hull's origin (bow to the right)")
    ax.set_ylabel("h / L at the hull")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("Wave profile along the IACC-like hull at 9 kn, at the end of the run")
    fig.tight_layout()
    fig.savefig(IMAGES / "iacc-wave-profile.png", dpi=110)
    print("wrote docs/images/iacc-towed-history.png and docs/images/iacc-wave-profile.png")


if __name__ == "__main__":
    main()
