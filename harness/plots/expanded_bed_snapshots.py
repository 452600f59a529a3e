#!/usr/bin/python3
"""Snapshot panels of the expanded bed: expanded_bed_snapshots.py SPEC.json OUT.png.

SPEC.json is written by harness::expanded_bed::snapshotFigure (harness/suites/ExpandedBedFigures.cpp):
kind ("particles" or "throats"), title, box_lo, box_hi (m) and panels [{label, csv}], one panel per
instant, side by side, in the x-z plane (the bed seen from the front; y is the periodic depth).
- particles (paper Fig. 8): the CSV of harness::writeParticlesCsv (id,x,y,z,r,vx,vy,vz,...); every
  particle is a circle of its radius, drawn to scale, coloured by its speed |v| (cm/s), one colour
  scale for all panels (its top at the 99th percentile, so a few fast particles do not wash it out).
- throats (paper Fig. 11): the CSV of writeThroatCsv (x0_m,...,z1_m,velocity_m_s); each throat is a
  stick between its two pore centres coloured by q / A_f on one log scale for all panels (1st to
  99.5th percentile); throats with no flow are left out.
Exit status 3 means matplotlib is missing. The PNG is written to a temporary name and renamed.
"""
import csv
import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import EllipseCollection, LineCollection
    from matplotlib.colors import LogNorm, Normalize
except ImportError as error:  # reported by the harness as "matplotlib is not available"
    print(f"matplotlib: {error}", file=sys.stderr)
    sys.exit(3)


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def percentile(values, q):
    v = sorted(values)
    if not v:
        return float("nan")
    k = min(len(v) - 1, max(0, int(round(q / 100.0 * (len(v) - 1)))))
    return v[k]


def main(spec_path, png_path):
    with open(spec_path) as f:
        spec = json.load(f)
    kind = spec["kind"]
    lo, hi = spec["box_lo"], spec["box_hi"]
    panels = [(p["label"], read_rows(p["csv"])) for p in spec["panels"] if os.path.exists(p["csv"])]
    if not panels:
        print("no snapshot CSV found", file=sys.stderr)
        return 1
    width, height = hi[0] - lo[0], hi[2] - lo[2]
    panel_w = max(1.6, min(3.2, 4.2 * width / height))
    fig, axes = plt.subplots(1, len(panels), figsize=(panel_w * len(panels) + 1.2, 4.6), squeeze=False)
    mm = 1e3
    if kind == "particles":
        speeds = [100.0 * math.sqrt(float(r["vx"]) ** 2 + float(r["vy"]) ** 2 + float(r["vz"]) ** 2)
                  for _, rows in panels for r in rows]
        top = percentile(speeds, 99.0)
        norm = Normalize(0.0, top if top > 0 else 1.0)
        label = "particle speed |v| (cm/s)"
    else:
        velocities = [float(r["velocity_m_s"]) for _, rows in panels for r in rows
                      if float(r["velocity_m_s"]) > 0]
        vmin, vmax = percentile(velocities, 1.0), percentile(velocities, 99.5)
        norm = LogNorm(vmin if vmin > 0 else 1e-6, vmax if vmax > vmin else vmin * 10)
        label = "throat velocity q / A_f (m/s)"
    mappable = None
    for ax, (title, rows) in zip(axes[0], panels):
        if kind == "particles":
            xy = [(float(r["x"]) * mm, float(r["z"]) * mm) for r in rows]
            d = [2.0 * float(r["r"]) * mm for r in rows]
            c = [100.0 * math.sqrt(float(r["vx"]) ** 2 + float(r["vy"]) ** 2 + float(r["vz"]) ** 2) for r in rows]
            coll = EllipseCollection(d, d, [0.0] * len(d), units="xy", offsets=xy,
                                     offset_transform=ax.transData, cmap="viridis", norm=norm,
                                     linewidths=0.0)
            coll.set_array(c)
        else:
            segs, c = [], []
            for r in rows:
                v = float(r["velocity_m_s"])
                if not v > 0:
                    continue
                segs.append([(float(r["x0_m"]) * mm, float(r["z0_m"]) * mm),
                             (float(r["x1_m"]) * mm, float(r["z1_m"]) * mm)])
                c.append(v)
            coll = LineCollection(segs, cmap="turbo", norm=norm, linewidths=0.5)
            coll.set_array(c)
        ax.add_collection(coll)
        mappable = coll
        ax.set_xlim(lo[0] * mm, hi[0] * mm)
        ax.set_ylim(lo[2] * mm, hi[2] * mm)
        ax.set_aspect("equal")
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("x (mm)", fontsize=8)
        ax.tick_params(labelsize=7)
    axes[0][0].set_ylabel("z (mm)", fontsize=8)
    fig.colorbar(mappable, ax=list(axes[0]), shrink=0.85, label=label)
    fig.suptitle(spec.get("title", ""), fontsize=10)
    tmp = png_path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, png_path)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
