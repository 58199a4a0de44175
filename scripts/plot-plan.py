#!/usr/bin/python3
"""Renders a `bathassist-cli plan` CSV (t,target_x,target_y,q_x,q_y,phi) to a PNG: the timed target path,
the commanded point q, and the obstacles given with the same --obstacle/--ellipse syntax as the CLI.
Canonical y grows downwards (image rows), so the plot's y axis is inverted to match the depth image.
Uses Debian python3-matplotlib, hence /usr/bin/python3 rather than whatever python3 is first on PATH.

usage: plot-plan.py PLAN.csv OUT.png [--obstacle CX,CY,R[,MARGIN]]... [--ellipse CX,CY,A,B,DEG[,MARGIN]]..."""
import argparse
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")  # headless: no display on CI machines
import matplotlib.patches as patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402


def numbers(text, what, counts):
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        sys.exit(f"plot-plan.py: {what} {text}: not a list of numbers")
    if len(values) not in counts:
        sys.exit(f"plot-plan.py: {what} {text}: expected {' or '.join(map(str, counts))} numbers")
    return values


def main():
    ap = argparse.ArgumentParser(description="Plot a bathassist-cli plan CSV with its obstacles.")
    ap.add_argument("csv")
    ap.add_argument("png")
    ap.add_argument("--obstacle", action="append", default=[], help="CX,CY,R[,MARGIN]")
    ap.add_argument("--ellipse", action="append", default=[], help="CX,CY,A,B,ANGLE_DEG[,MARGIN]")
    ap.add_argument("--title", default=None)
    args = ap.parse_args()

    cols = {k: [] for k in ("t", "target_x", "target_y", "q_x", "q_y", "phi")}
    try:
        with open(args.csv, newline="") as f:
            reader = csv.DictReader(f)
            missing = set(cols) - set(reader.fieldnames or [])
            if missing:
                sys.exit(f"plot-plan.py: {args.csv}: missing columns {sorted(missing)}")
            for row in reader:
                for k in cols:
                    cols[k].append(float(row[k]))
    except OSError as e:
        sys.exit(f"plot-plan.py: {args.csv}: {e.strerror}")
    if not cols["t"]:
        sys.exit(f"plot-plan.py: {args.csv}: no rows")

    fig, (ax, axphi) = plt.subplots(1, 2, figsize=(11, 5.2), gridspec_kw={"width_ratios": [1, 1.1]})
    ax.add_patch(patches.Rectangle((0, 0), 1, 1, fill=False, ec="black", lw=1))
    for o in args.obstacle:
        cx, cy, r, *m = numbers(o, "--obstacle", (3, 4))
        margin = m[0] if m else 0.0
        ax.add_patch(patches.Circle((cx, cy), r, color="tab:red", alpha=0.35, label="obstacle"))
        if margin > 0:
            ax.add_patch(patches.Circle((cx, cy), r + margin, fill=False, ec="tab:red", ls="--", label="margin"))
    for o in args.ellipse:
        cx, cy, a, b, deg, *m = numbers(o, "--ellipse", (5, 6))
        margin = m[0] if m else 0.0
        ax.add_patch(patches.Ellipse((cx, cy), 2 * a, 2 * b, angle=deg, color="tab:red", alpha=0.35, label="obstacle"))
        if margin > 0:
            ax.add_patch(patches.Ellipse((cx, cy), 2 * (a + margin), 2 * (b + margin), angle=deg, fill=False,
                                         ec="tab:red", ls="--", label="margin"))
    ax.plot(cols["target_x"], cols["target_y"], color="tab:blue", lw=1, ls="--", label="target q_d(t)")
    ax.plot(cols["q_x"], cols["q_y"], color="tab:green", lw=1.8, label="commanded q(t)")
    ax.plot(cols["q_x"][0], cols["q_y"][0], "go", ms=6)
    ax.set_xlim(-0.02, 1.02)
    ax.set_ylim(1.02, -0.02)
    ax.set_aspect("equal")
    ax.set_xlabel("x (canonical)")
    ax.set_ylabel("y (canonical)")
    handles, labels = ax.get_legend_handles_labels()
    unique = dict(zip(labels, handles))
    ax.legend(unique.values(), unique.keys(), loc="upper right", fontsize=8)
    ax.set_title(args.title or args.csv.split("/")[-1])

    err = [math.hypot(a - b, c - d) for a, b, c, d in zip(cols["q_x"], cols["target_x"], cols["q_y"], cols["target_y"])]
    axphi.plot(cols["t"], cols["phi"], color="tab:purple", label="phi")
    axphi.plot(cols["t"], err, color="tab:orange", label="|q - q_d|")
    axphi.set_xlabel("t (s)")
    axphi.set_yscale("symlog", linthresh=1e-3)
    axphi.grid(True, alpha=0.3)
    axphi.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.png, dpi=110)
    print(f"plot-plan.py: wrote {args.png}")


if __name__ == "__main__":
    main()
