#!/usr/bin/python3
"""Plots the towed IACC runs of validation/iacc_towed.sh.

Reads out/validation/iacc/<grid>/<case>/ (history.csv, wave_profile.csv) for the upright and the
heeled case and writes
  docs/images/iacc-towed-history.png   Ct with its means over each L/U, Fz, and the heeled case's
                                        side force Fy and yawing moment Mz against t U/L
  docs/images/iacc-wave-profile.png    h/L along the hull, both sides, both cases
  validation/iacc_towed.py [NIxNJxNK]  (default 30x12x16)"""
import csv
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


def lu_means(history, key):
    """(t, mean) of `key` over each whole L/U, each row held over its step."""
    sums = {}
    for r in history:
        k = int(float(r["time"]))
        s = sums.setdefault(k, [0.0, 0.0])
        s[0] += float(r["dt"])
        s[1] += float(r["dt"]) * float(r[key])
    return [(k + 0.5, s[1] / s[0]) for k, s in sorted(sums.items()) if s[0] > 0.99]


def main():
    IMAGES.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
    for case, label in CASES:
        h = rows(BASE / case / "history.csv")
        t = [float(r["time"]) for r in h]
        ax = axes[0][0]
        line, = ax.plot(t, [float(r["Ct"]) * 1e3 for r in h], lw=0.3, alpha=0.5)
        m = lu_means(h, "Ct")
        ax.plot([a for a, _ in m], [b * 1e3 for _, b in m], "o-", color=line.get_color(), label=label + ": mean over each L/U")
        axes[0][1].plot(t, [float(r["Fz_N"]) / 1e3 for r in h], lw=0.6, label=label)
        if "heel" in case:
            axes[1][0].plot(t, [float(r["Fy_N"]) for r in h], lw=0.3, color=line.get_color())
            m = lu_means(h, "Fy_N")
            axes[1][0].plot([a for a, _ in m], [b for _, b in m], "o-", color="k", label="mean over each L/U")
            axes[1][1].plot(t, [float(r["Mz_Nm"]) / 1e3 for r in h], lw=0.3, color=line.get_color())
            m = lu_means(h, "Mz_Nm")
            axes[1][1].plot([a for a, _ in m], [b / 1e3 for _, b in m], "o-", color="k", label="mean over each L/U")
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
