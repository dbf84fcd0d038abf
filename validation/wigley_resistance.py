#!/usr/bin/python3
"""Tabulates and plots the Wigley towing runs of validation/wigley_resistance.sh.

For every grid given (NIxNJxNK) it reads out/validation/wigley/<grid>/fn*/ (summary.json,
run_info.json, wave_profile.csv, history.csv) and the double body's <grid>/double-body/, and writes
  out/validation/wigley/resistance.csv          grid, Fn, Ct, Cf, Cp, Michell Cw, ITTC Cf, 1 + k,
                                                Ct_db and the wave resistance Ct - Ct_db, ...
  docs/images/wigley-resistance.png             Cp and Ct - Ct_db against Michell's Cw, Cf
                                                against ITTC-1957
  docs/images/wigley-wave-profile.png           h/L along the hull at every Fn (the finest grid
                                                that has them all)
  docs/images/wigley-wave-profile-grids.png     h/L along the hull at Fn 0.316 on every grid
  docs/images/wigley-ct-history.png             Ct against t U/L (the approach to steady state)
With three grids or more it adds the observed order of Ct, Cp, Cf (and Ct - Ct_db) at each Fn
from every three successive grids (coarse to fine, in the order given)."""
import csv
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

ROOT = Path(__file__).resolve().parent.parent
BASE = ROOT / "out" / "validation" / "wigley"
IMAGES = ROOT / "docs" / "images"


def read_run(folder):
    summary = json.loads((folder / "summary.json").read_text())
    info = json.loads((folder / "run_info.json").read_text())
    with open(folder / "wave_profile.csv") as f:
        profile = [(float(r["x_over_L"]), float(r["h_over_L_starboard"])) for r in csv.DictReader(f)]
    with open(folder / "history.csv") as f:
        rows = list(csv.DictReader(f))
    history = [(float(r["time"]), float(r["Ct"])) for r in rows]  # t U / L
    # the last steady-state window (one sloshing period, wigley_resistance.sh), from s to L / U
    session = json.loads((folder / "session.json").read_text())
    length = session["hull"]["reference_length_m"]
    speed = info["froude_number"] * math.sqrt(9.80665 * length)
    window = session["numerics"]["steady_state"].get("window_s", 0.0) * speed / length
    last = [r for r in rows if float(r["time"]) >= history[-1][0] - window]
    means = {c: sum(float(r[c]) for r in last) / len(last) for c in ("Ct", "Cf", "Cp")}
    return summary, info, profile, history, means


def observed_order(cells, phi):
    """Observed order p, the Richardson extrapolation and the fine grid's GCI from three grids,
    coarse to fine, of unequal refinement ratios (the fixed-point iteration of the ASME V&V
    procedure, h ~ cells^(-1/3)); None where the convergence is not monotone or the change grows
    with refinement (a negative order: the procedure's absolute value would hide it)."""
    r32, r21 = (cells[1] / cells[0]) ** (1 / 3), (cells[2] / cells[1]) ** (1 / 3)
    e32, e21 = phi[1] - phi[0], phi[2] - phi[1]  # medium - coarse, fine - medium
    if e21 == 0.0 or e32 / e21 <= 0.0:
        return None
    p = 2.0
    for _ in range(200):
        p_next = (math.log(e32 / e21) + math.log((r21 ** p - 1.0) / (r32 ** p - 1.0))) / math.log(r21)
        if p_next <= 0.0:
            return None
        if abs(p_next - p) < 1e-10:
            break
        p = p_next
    extrapolated = (r21 ** p * phi[2] - phi[1]) / (r21 ** p - 1.0)
    gci = 1.25 * abs(e21 / phi[2]) / (r21 ** p - 1.0)
    return p, extrapolated, gci


def describe_order(cells, phi):
    values = [f"{v:.5f}" for v in phi]
    found = observed_order(cells, phi)
    if found is None:
        if (phi[1] - phi[0]) * (phi[2] - phi[1]) <= 0.0:
            return f"{values}: not monotone, no observed order"
        return f"{values}: the change grows with refinement, no observed order"
    p, extrapolated, gci = found
    r32, r21 = (cells[1] / cells[0]) ** (1 / 3), (cells[2] / cells[1]) ** (1 / 3)
    return (f"{values} ratios {r32:.2f}, {r21:.2f}: observed order {p:.2f}, extrapolated {extrapolated:.5f}, "
            f"GCI fine {100 * gci:.1f} %")


def main(grids):
    rows, runs, double_body = [], {}, {}
    for grid in grids:
        folder = BASE / grid / "double-body"
        if (folder / "summary.json").exists():
            summary, info, _, _, means = read_run(folder)
            # ITTC-1978's form factor: the double body's resistance on the ITTC-1957 line
            double_body[grid] = {**means, "one_plus_k": means["Ct"] / info["cf_ittc1957"],
                                 "t_L_over_U": info["time_L_over_U"], "converged": summary["converged"]}
            print(f"{grid} double body: Ct_db {means['Ct']:.5f} Cf {means['Cf']:.5f} Cp {means['Cp']:.5f}, "
                  f"1 + k = Ct_db / Cf_ITTC = {double_body[grid]['one_plus_k']:.3f}, t U/L {info['time_L_over_U']:.2f}, "
                  f"steady {summary['converged']}")
        for folder in sorted((BASE / grid).glob("fn*")):
            if not (folder / "summary.json").exists():
                print(f"{folder}: no summary.json (run failed or still going)")
                continue
            summary, info, profile, history, means = read_run(folder)
            fn = info["froude_number"]
            runs[(grid, fn)] = (summary, info, profile, history)
            # coefficients averaged over the last window (its steps weighted alike), not the last
            # step's, which the basin's sloshing still moves
            rows.append({"grid": grid, "cells": summary["cells"], "fn": fn, "ct": means["Ct"], "cf": means["Cf"],
                         "cp": means["Cp"], "cw_michell": info.get("cw_michell", float("nan")),
                         "cf_ittc1957": info["cf_ittc1957"],
                         "cf_over_ittc": means["Cf"] / info["cf_ittc1957"],
                         # the viscous resistance, Ct less the thin-ship wave part, on the ITTC line
                         "one_plus_k": (means["Ct"] - info.get("cw_michell", float("nan"))) / info["cf_ittc1957"],
                         "ct_double_body": double_body.get(grid, {}).get("Ct", float("nan")),
                         # the wave resistance: Ct less the same grid's double-body (viscous) Ct
                         "cw_cfd": means["Ct"] - double_body.get(grid, {}).get("Ct", float("nan")),
                         "steps": summary["steps"], "t_L_over_U": info["time_L_over_U"],
                         "converged": summary["converged"], "wall_s": summary["wall_s"]})
    if not rows:
        sys.exit("no finished runs under " + str(BASE))
    BASE.mkdir(parents=True, exist_ok=True)
    with open(BASE / "resistance.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    print(f"{'grid':>10} {'Fn':>6} {'Ct':>9} {'Cf':>9} {'Cp':>9} {'Cw Mich':>9} {'Cf ITTC':>9} {'1+k':>6} "
          f"{'Cf/ITTC':>7} {'Ct-Ct_db':>9} {'t U/L':>6} {'steady':>6}")
    for r in rows:
        print(f"{r['grid']:>10} {r['fn']:6.3f} {r['ct']:9.5f} {r['cf']:9.5f} {r['cp']:9.5f} {r['cw_michell']:9.5f} "
              f"{r['cf_ittc1957']:9.5f} {r['one_plus_k']:6.3f} {r['cf_over_ittc']:7.3f} {r['cw_cfd']:9.5f} {r['t_L_over_U']:6.2f} "
              f"{str(r['converged']):>6}")

    for n in range(len(grids) - 2):  # observed order from three grids, coarse to fine (generalised Richardson)
        triplet = grids[n:n + 3]
        cells = [next(r["cells"] for r in rows if r["grid"] == g) for g in triplet]
        for fn in sorted({r["fn"] for r in rows}):
            for key in ("ct", "cp", "cf", "cw_cfd"):
                phi = [next((r[key] for r in rows if r["grid"] == g and r["fn"] == fn), None) for g in triplet]
                if None in phi or any(math.isnan(v) for v in phi):
                    continue
                print(f"{' / '.join(triplet)} Fn {fn:.3f} {key}: {describe_order(cells, phi)}")
    if len(grids) >= 3:
        print("(GCI: the fine grid's grid-convergence index, 1.25 |phi_fine - phi_medium| / |phi_fine| / (r^p - 1))")

    IMAGES.mkdir(parents=True, exist_ok=True)
    fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
    for grid in grids:
        rs = sorted((r for r in rows if r["grid"] == grid), key=lambda r: r["fn"])
        fns = [r["fn"] for r in rs]
        line, = a.plot(fns, [1e3 * r["cp"] for r in rs], "o-", label=f"CFD Cp, {grid}")
        if grid in double_body:
            a.plot(fns, [1e3 * r["cw_cfd"] for r in rs], "s:", color=line.get_color(), label=f"CFD Ct - Ct_db, {grid}")
        b.plot(fns, [1e3 * r["cf"] for r in rs], "o-", label=f"CFD Cf, {grid}")
    rs = sorted(rows, key=lambda r: r["fn"])
    a.plot([r["fn"] for r in rs], [1e3 * r["cw_michell"] for r in rs], "k--", label="Michell thin ship Cw")
    b.plot([r["fn"] for r in rs], [1e3 * r["cf_ittc1957"] for r in rs], "k--", label="ITTC-1957 line")
    a.set_xlabel("Fn")
    a.set_ylabel("1000 C (on 0.5 rho U^2 S)")
    a.set_title("Wigley hull: pressure (wave) resistance")
    b.set_xlabel("Fn")
    b.set_title("Wigley hull: friction, Re from the session")
    for ax in (a, b):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(IMAGES / "wigley-resistance.png", dpi=120)

    runs_per_grid = {g: sum(1 for key in runs if key[0] == g) for g in grids}
    finest = [g for g in grids if runs_per_grid[g] == max(runs_per_grid.values())][-1]
    fig, ax = plt.subplots(figsize=(8, 4))
    for (grid, fn), (_, _, profile, _) in sorted(runs.items()):
        if grid == finest:
            ax.plot([p[0] for p in profile], [p[1] for p in profile], label=f"Fn {fn:.3f}")
    ax.set_xlabel("x / L (bow at +0.5)")
    ax.set_ylabel("h / L")
    ax.invert_xaxis()
    ax.set_title(f"Wigley hull: wave profile along the hull ({finest})")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(IMAGES / "wigley-wave-profile.png", dpi=120)

    fig, ax = plt.subplots(figsize=(8, 4))
    for (grid, fn), (summary, _, profile, _) in runs.items():
        if abs(fn - 0.316) < 1e-9:
            ax.plot([p[0] for p in profile], [p[1] for p in profile], label=f"{grid}, {summary['cells']} cells")
    ax.set_xlabel("x / L (bow at +0.5)")
    ax.set_ylabel("h / L")
    ax.invert_xaxis()
    ax.set_title("Wigley hull: wave profile along the hull at Fn 0.316 on each grid")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(IMAGES / "wigley-wave-profile-grids.png", dpi=120)

    fig, ax = plt.subplots(figsize=(8, 4))
    for (grid, fn), (_, _, _, history) in sorted(runs.items()):
        if grid == finest:
            ax.plot([h[0] for h in history], [1e3 * h[1] for h in history], label=f"Fn {fn:.3f}")
    ax.set_xlabel("t U / L")
    ax.set_ylabel("1000 Ct")
    ax.set_title(f"Wigley hull: approach to steady resistance ({finest})")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(IMAGES / "wigley-ct-history.png", dpi=120)
    print("wrote", BASE / "resistance.csv", "and docs/images/wigley-*.png")


def check_order():
    """The observed-order routine on sequences of known order and limit, on this study's unequal
    grid ratios; exit status 1 if it misses one (ctest validation.ObservedOrderOfTheGridStudy)."""
    cells, failures = [5760, 20102, 45000], 0
    for order in (1.0, 1.5, 2.0):
        phi = [1.0 + 0.5 * (20.0 * c ** (-1 / 3)) ** order for c in cells]
        p, limit, _ = observed_order(cells, phi)
        ok = abs(p - order) < 1e-6 and abs(limit - 1.0) < 1e-9
        failures += not ok
        print(f"order {order}: {describe_order(cells, phi)} (limit 1) {'ok' if ok else 'WRONG'}")
    phi = [1.2, 0.9, 1.1]  # not monotone: no order
    failures += observed_order(cells, phi) is not None
    print(f"oscillating {phi}: {describe_order(cells, phi)}")
    phi = [1.0, 1.1, 1.3]  # monotone, but the finer step changes phi more: diverging, no order
    failures += observed_order(cells, phi) is not None
    print(f"diverging {phi}: {describe_order(cells, phi)}")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    if sys.argv[1:] == ["--check-order"]:
        check_order()
    main(sys.argv[1:] or ["40x16x20"])
