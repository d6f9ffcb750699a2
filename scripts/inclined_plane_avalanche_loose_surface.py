#!/usr/bin/python3
"""The late pore pressure of the loose avalanche
(prm/verification/inclined_plane_avalanche.prm at phi_pl,0 = 0.519, phi_o =
0.561): runs it to the end time on 20 and 40 (the scene's) rows of cells
with the surface cells read as packed ('Packing
surface/Cell closures = packed part') and phi moved with the sharp surface ('Packing
surface/Transport = sharp surface'), p_ss capped by the cell below, and on 40 rows
with the closures of the cell means and upwind transport (the code's
defaults), two runs at a time, all at
steps of up to 0.05 s;
plots the basal excess pore pressure and the surface velocity
against time and the final profiles of phi and u_s per row; prints the
pressure and velocity at a few times and the state of the top rows at the
end. Runs are kept in the work directory and reused when they reached the
end time with the same entries (scene_variant.run_cached).
  scripts/inclined_plane_avalanche_loose_surface.py [build/dilatant]
      [end time (s)] [png] [work directory]
"""
import concurrent.futures
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scene_variant import AVALANCHE_STEPPING, CELL_MEANS, PACKED_SURFACE, run_cached
from statistics_file import read_statistics

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
exe = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "dilatant")
end_time = float(sys.argv[2]) if len(sys.argv) > 2 else 800
png = sys.argv[3] if len(sys.argv) > 3 else os.path.join(
    root, "doc", "verification", "inclined_plane_avalanche_loose_surface.png")
work = sys.argv[4] if len(sys.argv) > 4 else os.path.join(
    root, "build", "inclined_plane_avalanche_loose_runs")
scene = os.path.join(root, "prm", "verification", "inclined_plane_avalanche.prm")

common = {
    "Initial state/Initial plastic solid fraction": 0.519,
    "Time stepping/End time": "%g" % end_time,
    **AVALANCHE_STEPPING,
    "Field output/Time between field output": "%g" % min(100, end_time),
}
packed = dict(PACKED_SURFACE)
variants = {
    "20 rows, packed, sharp": dict(packed, **{"Geometry/Y repetitions": 20}),
    "40 rows, packed, sharp": dict(packed),
    "40 rows, cell mean": dict(CELL_MEANS),
}


def directory(name):
    return os.path.join(work, name.replace(" ", "_").replace(",", ""))


def run(name):
    entries = dict(common)
    entries.update(variants[name])
    run_cached(exe, scene, directory(name), entries, end_time)


os.makedirs(work, exist_ok=True)
with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    # The finest mesh first: the runs of a pool of two end closer together.
    list(pool.map(run, sorted(variants, key=lambda name: (-int(
        variants[name].get("Geometry/Y repetitions", 40)), "packed" in name))))

times = [t for t in (50, 100, 200, 400, 600, 800, 1600, 3200) if t <= end_time]
print("basal excess pore pressure (Pa) and u_s(4.7 mm) (m/s):")
print("| run | " + " | ".join("t = %g s" % t for t in times) + " |")
print("|---" * (len(times) + 1) + "|")
fig, (ax_p, ax_u, ax_y) = plt.subplots(1, 3, figsize=(15, 4.5))
for name in variants:
    out = directory(name)
    s = read_statistics(os.path.join(out, "statistics"))
    t = s["Time (s)"]
    p = s["Pore pressure at (0.000175, 0) (Pa)"]
    u = s["Solid velocity x at (0.000175, 0.0047) (m/s)"]
    print("| %s | " % name + " | ".join(
        "%.4f, %.3e" % (np.interp(T, t, p), np.interp(T, t, u)) for T in times) + " |")
    line, = ax_p.plot(t, p, label=name)
    ax_u.plot(t, 1e3 * u, color=line.get_color(), label=name)
    rows = np.loadtxt(os.path.join(out, "solid_fraction_rows.txt"))
    y, phi, u_rows = rows[:, 0], rows[:, 1], rows[:, 5]
    top = y < 0.0052
    ax_y.plot(phi[top], 1e3 * y[top], "o-", ms=3, color=line.get_color(),
              label=name)
print("top rows at t = %g s (cell centres): y (mm), phi, u_s (m/s)" % end_time)
for name in variants:
    rows = np.loadtxt(os.path.join(directory(name), "solid_fraction_rows.txt"))
    layer = np.where(rows[:, 1] > 1e-3)[0]
    top = layer[-3:]
    print("  %s: " % name + "; ".join(
        "%.4f %.4f %.3e" % (1e3 * rows[i, 0], rows[i, 1], rows[i, 5]) for i in top))
ax_p.axhline(0, color="gray", lw=0.5)
ax_p.set_xlabel("time (s)")
ax_p.set_ylabel("basal excess pore pressure (Pa)")
ax_p.legend(fontsize=8)
ax_u.set_xlabel("time (s)")
ax_u.set_ylabel("u_s at y = 4.7 mm (mm/s)")
ax_y.set_xlabel("phi per row of cells at the end")
ax_y.set_ylabel("y (mm)")
ax_y.set_ylim(4.0, 5.2)
fig.suptitle(r"Loose avalanche ($\phi_o$ = 0.561): the late pore pressure with "
             "the surface cell read as packed and a sharp surface (two "
             "meshes), and with the closures of its mean phi")
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote " + png)
