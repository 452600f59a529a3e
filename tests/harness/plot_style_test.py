#!/usr/bin/python3
"""The one plot style (harness/plots/xy.py): plot_style_test.py PLOTS_DIR WORK_DIR.

Draws a spec with 9 series (every style; the first a reference curve with a tolerance band), a
highlight and 3 reference lines, one with a tolerance band, and checks the figure matplotlib built: no two drawn lines share a colour, the
series differ in dash pattern or marker from their neighbours, the band is a shaded span of
+- band around its line, and both axes carry a unit ("(-)" added to the dimensionless label).
Exit 77 (ctest SKIP) without matplotlib.
"""
import json
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import to_hex
except ImportError as error:
    print(f"skipped: {error}")
    sys.exit(77)


def main(plots_dir, work):
    sys.path.insert(0, plots_dir)
    import xy

    os.makedirs(work, exist_ok=True)
    styles = ["line", "linepoints", "dashed", "scatter", "step"]
    spec = {
        "title": "style", "x_label": "Re", "y_label": "k / d^2 (-)", "log_x": False, "log_y": False,
        "series": [{"label": f"s{k}", "style": styles[k % 5], "x": [1, 2, 3], "y": [k, k + 1, k + 2]} for k in range(9)],
        "lines": [{"value": 1.0, "vertical": False, "label": "Ergun", "band": 0.1},
                  {"value": 2.0, "vertical": False, "label": "u_mf network"},
                  {"value": 2.5, "vertical": True, "label": "limit"}],
        "highlight": {"label": "front", "style": "line", "x": [1, 2], "y": [0.5, 0.6]},
    }
    spec["series"][0]["y_band"] = [0.1, 0.2, 0.3]  # a reference curve with its tolerance
    path = os.path.join(work, "style.json")
    with open(path, "w") as f:
        json.dump(spec, f)
    xy.main(path, os.path.join(work, "style.png"))
    ax = plt.gcf().axes[0]
    failures = []
    colours = [to_hex(line.get_color()) for line in ax.lines]
    if len(ax.lines) != 9 + 1 + 3:
        failures.append(f"{len(ax.lines)} lines drawn, expected 13")
    if len(set(colours)) != len(colours):
        failures.append(f"colours repeat: {colours}")
    looks = [(str(line.get_linestyle()), str(line.get_marker())) for line in ax.lines[:9]]
    for k in range(8):
        if looks[k] == looks[k + 1] and colours[k] == colours[k + 1]:
            failures.append(f"series {k} and {k + 1} look alike")
    def y_range(patch):  # axhspan: a polygon with y in data coordinates
        ys = [v[1] for v in patch.get_xy()]
        return min(ys), max(ys)

    bands = [p for p in ax.patches if hasattr(p, "get_xy") and all(abs(a - b) < 1e-12 for a, b in zip(y_range(p), (0.9, 1.1)))]
    if len(bands) != 1:
        failures.append(f"expected one band 0.9..1.1 around the Ergun line, found {len(bands)} of {len(ax.patches)} patches")
    elif to_hex(bands[0].get_facecolor()) != colours[10]:
        failures.append("the band is not in its line's colour")
    fills = [c for c in ax.collections if type(c).__name__ in ("PolyCollection", "FillBetweenPolyCollection")]
    if len(fills) != 1:
        failures.append(f"expected one tolerance band around series 0, found {len(fills)}")
    else:
        ys = fills[0].get_paths()[0].vertices[:, 1]
        if abs(ys.min() - (-0.1)) > 1e-12 or abs(ys.max() - 2.3) > 1e-12:
            failures.append(f"series band spans {ys.min()}..{ys.max()}, expected -0.1..2.3")
        elif to_hex(fills[0].get_facecolor()[0]) != colours[0]:
            failures.append("the series band is not in its series' colour")
    if ax.get_xlabel() != "Re (-)":
        failures.append(f"x label {ax.get_xlabel()!r}: the dimensionless label gets (-)")
    if ax.get_ylabel() != "k / d^2 (-)":
        failures.append(f"y label {ax.get_ylabel()!r} changed")
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main(*sys.argv[1:])
