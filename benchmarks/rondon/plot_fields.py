#!/usr/bin/python3
"""Maps of one field output of a Rondon run: solid fraction, plastic solid
fraction, excess pore pressure and solid speed, with the basal probes.

    benchmarks/rondon/plot_fields.py RUN_DIRECTORY TIME OUT.png

RUN_DIRECTORY is the run's 'Output directory'; TIME (s) picks the field
output nearest to it (fields.pvd). Needs Debian's python3-meshio."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as tri  # noqa: E402
import numpy as np  # noqa: E402

from dilatant_tools import fields as field_files  # noqa: E402


def main():
    run, time, png = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    t, pvtu = min(field_files.outputs(run), key=lambda o: abs(o[0] - time))
    meshes = field_files.pieces(pvtu)
    points = np.vstack([m.points for m in meshes])
    data = {k: np.concatenate([m.point_data[k] for m in meshes]) for k in meshes[0].point_data}
    speed = np.linalg.norm(data["solid_velocity"][:, :2], axis=1)
    fields = [("solid_fraction", data["solid_fraction"], "phi", "viridis"),
              ("plastic_solid_fraction", data["plastic_solid_fraction"], "phi_pl", "viridis"),
              ("pore_pressure", data["pore_pressure"], "excess pore pressure (Pa)", "RdBu_r"),
              ("solid speed", speed, "|u_s| (m/s)", "magma")]
    fig, axes = plt.subplots(len(fields), 1, figsize=(8, 2.4 * len(fields)), sharex=True)
    triangles = tri.Triangulation(points[:, 0], points[:, 1])
    for ax, (name, values, label, cmap) in zip(axes, fields):
        if name == "plastic_solid_fraction":
            # phi_pl only means something inside the packing.
            values = np.where(data["solid_fraction"] > 0.3, values, np.nan)
        kwargs = {}
        if name == "pore_pressure":
            bound = np.nanmax(np.abs(values))
            kwargs = {"vmin": -bound, "vmax": bound}
        shown_triangles = tri.Triangulation(points[:, 0], points[:, 1], triangles.triangles,
                                            mask=np.isnan(values)[triangles.triangles].any(axis=1))
        shown = ax.tricontourf(shown_triangles, np.nan_to_num(values, nan=np.nanmean(values)),
                               40, cmap=cmap, **kwargs)
        fig.colorbar(shown, ax=ax, label=label)
        ax.plot([0.02, 0.03], [0.001, 0.001], "k^", ms=6)
        ax.set_aspect("equal")
        ax.set_ylim(0, 0.06)
        ax.set_xlim(0, 0.15)
        ax.set_ylabel("y (m)")
    axes[-1].set_xlabel("x (m)")
    axes[0].set_title("%s at t = %.3g s (triangles: basal probes)" % (run.rstrip("/").rsplit("/", 1)[-1], t))
    fig.tight_layout()
    fig.savefig(png, dpi=90)


if __name__ == "__main__":
    main()
