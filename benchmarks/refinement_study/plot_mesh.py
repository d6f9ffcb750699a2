#!/usr/bin/python3
"""The mesh of an adaptive run at given times: every cell outlined and
filled with its solid fraction, one panel a time.

    benchmarks/refinement_study/plot_mesh.py RUN_DIRECTORY OUT.png TIME... \
        [--xmax X] [--ymax Y]

RUN_DIRECTORY is the run's 'Output directory'; each TIME (s) picks the field
output nearest to it (fields.pvd). Needs Debian's python3-meshio."""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from dilatant_tools import fields  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run")
    parser.add_argument("png")
    parser.add_argument("times", nargs="+", type=float)
    parser.add_argument("--xmax", type=float)
    parser.add_argument("--ymax", type=float)
    args = parser.parse_args()

    outputs = fields.outputs(args.run)
    fig, axes = plt.subplots(len(args.times), 1, figsize=(8, 2.6 * len(args.times)),
                             sharex=True, squeeze=False)
    for ax, time in zip(axes[:, 0], args.times):
        t, pvtu = min(outputs, key=lambda o: abs(o[0] - time))
        boxes, phi = fields.cell_boxes(pvtu, "solid_fraction")
        cells = PatchCollection([Rectangle((x0, y0), x1 - x0, y1 - y0) for x0, y0, x1, y1 in boxes],
                                cmap="viridis", edgecolor="k", linewidth=0.3)
        cells.set_array(phi)
        cells.set_clim(0, 0.6)
        ax.add_collection(cells)
        fig.colorbar(cells, ax=ax, label="phi")
        ax.set_xlim(0, args.xmax or boxes[:, 2].max())
        ax.set_ylim(0, args.ymax or boxes[:, 3].max())
        ax.set_aspect("equal")
        ax.set_ylabel("y (m)")
        ax.set_title("t = %.3g s: %d cells" % (t, len(boxes)), fontsize=9)
    axes[-1, 0].set_xlabel("x (m)")
    fig.tight_layout()
    fig.savefig(args.png, dpi=100)
    print("wrote " + args.png)


if __name__ == "__main__":
    main()
