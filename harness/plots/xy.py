#!/usr/bin/python3
"""Line/scatter plot for porebench reports: xy.py SPEC.json OUT.png.

SPEC.json is written by harness::makePlot (harness/Plot.hpp): title, x_label, y_label, log_x,
log_y, series [{label, style, x, y, y_error?}], lines [{value, vertical, label}], highlight.
Exit status 3 means matplotlib is missing. The PNG is written to a temporary name and renamed.
"""
import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as error:  # reported by the harness as "matplotlib is not available"
    print(f"cannot import matplotlib: {error}", file=sys.stderr)
    sys.exit(3)


def finite(xs, ys):
    pairs = [(x, y) for x, y in zip(xs, ys) if x is not None and y is not None and math.isfinite(x) and math.isfinite(y)]
    return [p[0] for p in pairs], [p[1] for p in pairs]


def main(spec_path, png_path):
    with open(spec_path) as f:
        spec = json.load(f)
    fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=110)
    styles = {
        "line": dict(linestyle="-", marker=None),
        "linepoints": dict(linestyle="-", marker="o", markersize=4),
        "dashed": dict(linestyle="--", marker=None),
        "scatter": dict(linestyle="none", marker="o", markersize=5),
        "step": dict(drawstyle="steps-mid", linestyle="-", marker=None),
    }
    for s in spec["series"]:
        x, y = finite(s["x"], s["y"])
        kw = styles.get(s.get("style", "line"), styles["line"])
        if s.get("y_error"):
            ax.errorbar(s["x"], s["y"], yerr=s["y_error"], label=s["label"], capsize=3, **kw)
        else:
            ax.plot(x, y, label=s["label"], **kw)
    if spec.get("highlight"):
        h = spec["highlight"]
        x, y = finite(h["x"], h["y"])
        ax.plot(x, y, linestyle="-", marker="*", markersize=11, color="black", label=h["label"])
    # Reference lines: distinct colours and dash patterns so that several can be told apart.
    line_colours = ["dimgrey", "tab:red", "tab:green", "tab:purple", "tab:brown"]
    line_styles = [":", "--", "-.", (0, (5, 2, 1, 2)), (0, (1, 1))]
    for k, line in enumerate(spec.get("lines", [])):
        draw = ax.axvline if line["vertical"] else ax.axhline
        draw(line["value"], color=line_colours[k % len(line_colours)], linestyle=line_styles[k % len(line_styles)],
             linewidth=1.2, label=line["label"] or None)
    if spec.get("log_x"):
        ax.set_xscale("log")
    if spec.get("log_y"):
        ax.set_yscale("log")
    ax.set_xlabel(spec.get("x_label", ""))
    ax.set_ylabel(spec.get("y_label", ""))
    ax.set_title(spec.get("title", ""))
    ax.grid(True, which="both", alpha=0.3)
    if any(s["label"] for s in spec["series"]) or spec.get("lines"):
        ax.legend(fontsize=8)
    fig.tight_layout()
    tmp = png_path + ".tmp.png"
    fig.savefig(tmp)
    os.replace(tmp, png_path)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print("usage: xy.py SPEC.json OUT.png", file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1], sys.argv[2])
