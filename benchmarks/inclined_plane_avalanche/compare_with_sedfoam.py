#!/usr/bin/python3
"""The submerged avalanche (prm/verification/inclined_plane_avalanche.prm)
against SedFoam's result for the same model: the figure of its tutorial
laminar/1DWetAvalanche (doc/images/1DWetAvalancheResults.png in the SedFoam
repository, release 2212), which shows the surface velocity and the basal
excess pore pressure of its run at phi_0 = 0.592 (alphaPlastic = 0.575)
beside the measurements of Pailha et al. (2008).

SedFoam's curve is read off that figure (the line with '+' markers, dark
blue): the axes are calibrated on the figure's grid lines, and the reading
is checked on the measured curve of phi_0 = 0.592 drawn in the same colour
when the measured series are given (the directory of
benchmarks/inclined_plane_avalanche/compare_with_measurements.py). The tutorial's
run settles a suspension for 200 s under vertical gravity with the
dilatancy off, then tilts to 25 degrees; its plastic fraction is 0.575,
its solid volume 0.552 x 5.522 mm per unit area (the tanh profile of its
funkySetFieldsDict), its velocity is that of the first cell above the bed
with phi < 0.54 (the surface), its pressure that of its fifth cell (0.54 mm
above the bed).

Our runs: the scene at phi_pl,0 = 0.575 with the same solid volume (layer
5.164 mm, so that phi_o h_o = 3.048 mm; 40 rows of 184 um cells, the
velocity probe at 0.959 h as the 4.7 mm of the 4.9 mm scene), settled
normal to the bed as in the verification page, with the scene's surface
cells (cell means) and with the packed surface and the cell-weight cap.
Prints a table at chosen times and writes a PNG.

  benchmarks/inclined_plane_avalanche/compare_with_sedfoam.py FIGURE [MEASUREMENTS]
      [build/dilatant] [png] [work directory]

(MEASUREMENTS may be '-' to skip the check of the reading.) Runs are kept
in the work directory and reused.
"""
import concurrent.futures
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from dilatant_tools.measurements import read_series
from dilatant_tools.avalanche import AVALANCHE_STEPPING, CELL_MEANS, SCENE_SURFACE
from dilatant_tools.statistics import read_statistics
from dilatant_tools.variants import run_cached

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
args = sys.argv[1:]
if len(args) < 1:
    sys.exit(__doc__)
figure = args[0]
measurements = args[1] if len(args) > 1 and args[1] != "-" else None
exe = args[2] if len(args) > 2 else os.path.join(root, "build", "dilatant")
png = args[3] if len(args) > 3 else os.path.join(
    root, "doc", "validation", "inclined_plane_avalanche_sedfoam.png")
work = args[4] if len(args) > 4 else os.path.join(
    root, "build", "inclined_plane_avalanche_sedfoam_runs")
scene = os.path.join(root, "prm", "verification", "inclined_plane_avalanche.prm")

# Scales of the figure: t / sqrt(d/g), v / sqrt(g d), p / (rho_f g h).
d, g, rho_f, h = 160e-6, 9.81, 1041.0, 0.0049
time_scale = np.sqrt(d / g)              # s
velocity_scale = 1e3 * np.sqrt(g * d)    # mm/s
pressure_scale = rho_f * g * h           # Pa

# ---------------------------------------------------------------- reading
image = mpimg.imread(figure)[:, :, :3]
if image.shape[:2] != (890, 2409):
    sys.exit("%s: %d x %d pixels, not the 2409 x 890 of SedFoam 2212's "
             "1DWetAvalancheResults.png" % (figure, image.shape[1], image.shape[0]))
gray = ((np.ptp(image, axis=2) < 0.02) & (image[:, :, 0] > 0.6)
        & (image[:, :, 0] < 0.95))
navy = (image[:, :, 0] < 0.2) & (image[:, :, 1] < 0.2) & (image[:, :, 2] > 0.3)

# Grid lines (pixel column or row, value), found as the columns and rows of
# light gray in each panel; the value at each is the figure's tick label.
panels = {
    "velocity": {"x": [(207.5, 0), (359.5, 25000), (511.5, 50000), (663.5, 75000),
                       (815.5, 100000), (966.5, 125000), (1118.5, 150000)],
                 "y": [(606.5, 0.005), (490.5, 0.010), (374.5, 0.015),
                       (259.5, 0.020), (143.5, 0.025)],
                 "columns": (205, 1177), "rows": (30, 720)},
    "pressure": {"x": [(1424.5, 0), (1572.5, 25000), (1721.5, 50000), (1870.5, 75000),
                       (2019.5, 100000), (2168.5, 125000), (2316.5, 150000)],
                 "y": [(84.5, 0.10), (230.5, 0.05), (377.0, 0.0), (523.5, -0.05),
                       (670.5, -0.10)],
                 "columns": (1422, 2374), "rows": (30, 720)}}
for name, panel in panels.items():
    c0, c1 = panel["columns"]
    r0, r1 = panel["rows"]
    for column, _ in panel["x"]:
        share = gray[r0:r1, int(column - 1):int(column + 2)].any(axis=1).mean()
        if share < 0.5:
            sys.exit("%s: no grid line at column %g of the %s panel" % (figure, column, name))
    for row, _ in panel["y"]:
        share = gray[int(row - 1):int(row + 2), c0:c1].any(axis=0).mean()
        if share < 0.5:
            sys.exit("%s: no grid line at row %g of the %s panel" % (figure, row, name))
    panel["to_x"] = np.polyfit([v for _, v in panel["x"]], [c for c, _ in panel["x"]], 1)
    panel["to_value"] = np.polyfit([r for r, _ in panel["y"]], [v for _, v in panel["y"]], 1)


def dark_blue_curves(panel, t):
    """Values of the dark blue curves at dimensionless time t, upper first
    (the centres of the runs of dark blue pixels in the three columns at
    t). In the pressure panel the legend (above p = 0 right of t = 85000)
    is left out."""
    column = int(round(np.polyval(panel["to_x"], t)))
    r0, r1 = panel["rows"]
    hit = navy[r0:r1, column - 1:column + 2].any(axis=1)
    rows = np.nonzero(hit)[0] + r0
    runs = np.split(rows, np.nonzero(np.diff(rows) > 2)[0] + 1) if len(rows) else []
    values = [np.polyval(panel["to_value"], run.mean()) for run in runs]
    if panel is panels["pressure"]:
        values = [v for v in values if v < -0.001]
    return sorted(values, reverse=True)


# SedFoam's run is the upper of the two dark blue curves from t = 50 s on
# (below, the measured curve of phi_0 = 0.592 crosses it).
times = [50, 100, 150, 200, 250, 300, 350, 400, 450, 500, 550, 600]
sedfoam_u, sedfoam_p, measured_read_u, measured_read_p = [], [], [], []
for t in times:
    u = dark_blue_curves(panels["velocity"], t / time_scale)
    p = dark_blue_curves(panels["pressure"], t / time_scale)
    sedfoam_u.append(u[0] * velocity_scale)
    sedfoam_p.append(p[0] * pressure_scale)
    measured_read_u.append(u[-1] * velocity_scale if len(u) > 1 else np.nan)
    measured_read_p.append(p[-1] * pressure_scale if len(p) > 1 else np.nan)


if measurements:
    measured_u = read_series(os.path.join(measurements, "v_t_exp_592.txt"))
    measured_p = read_series(os.path.join(measurements, "p_t_exp_592.txt"))
    print("Check of the reading on the measured curve of phi_0 = 0.592 "
          "(read off the figure / from the data file):\n")
    print("| t (s) | u (mm/s), read / file | basal p (Pa), read / file |")
    print("|---|---|---|")
    for t, ru, rp in zip(times, measured_read_u, measured_read_p):
        cells = []
        for read, (ts, vs), fmt in ((ru, measured_u, "%.3f"), (rp, measured_p, "%.2f")):
            inside = ts[0] <= t <= ts[-1] and not np.isnan(read)
            cells.append((fmt % read + " / " + fmt % np.interp(t, ts, vs)) if inside else "–")
        if cells != ["–", "–"]:
            print("| %g | %s | %s |" % (t, cells[0], cells[1]))
    print()

# ---------------------------------------------------------------- our runs
# The scene scaled by 5.164/4.9: phi_o h_o = 0.5905 x 5.164 mm = 3.048 mm,
# 28 of the 40 rows in the layer, the probe at 0.959 h.
column_height, tank_height, probe_y = 0.005164, 0.007377, 0.004953
common = {
    "Initial state/Initial plastic solid fraction": 0.575,
    "Geometry/Column height": column_height,
    "Geometry/Tank height": tank_height,
    "Probes/Solid velocity points": "0.000175, %g" % probe_y,
    "Time stepping/End time": 620,
    **AVALANCHE_STEPPING,
    "Field output/Time between field output": 620}
variants = {
    "cell means": dict(CELL_MEANS),
    "packed surface, cell-weight cap": dict(SCENE_SURFACE)}
os.makedirs(work, exist_ok=True)


def directory(name):
    return os.path.join(work, name.replace(", ", "_").replace(" ", "_"))


with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    list(pool.map(lambda name: run_cached(exe, scene, directory(name),
                                          {**common, **variants[name]}, 620),
                  variants))

computed = {}
for name in variants:
    s = read_statistics(os.path.join(directory(name), "statistics"))
    computed[name] = (s["Time (s)"],
                      1e3 * s["Solid velocity x at (0.000175, %g) (m/s)" % probe_y],
                      s["Pore pressure at (0.000175, 0) (Pa)"])
    log = open(directory(name) + ".log").read()
    phi_o = log.split("phi_o = ")[1].split()[0]
    print("%s: phi_o = %s over h_o = %g m, %d step cuts" %
          (name, phi_o, column_height, log.count("repeating it with")))
print()
print("| t (s) | u (mm/s): SedFoam (read) | " +
      " | ".join("ours, %s" % n for n in variants) +
      " | basal p (Pa): SedFoam (read) | " +
      " | ".join("ours, %s" % n for n in variants) + " |")
print("|---|---|" + "---|" * len(variants) + "---|" + "---|" * len(variants))
for i, t in enumerate(times):
    u_ours = ["%.3f" % np.interp(t, c[0], c[1]) for c in computed.values()]
    p_ours = ["%.2f" % np.interp(t, c[0], c[2]) for c in computed.values()]
    print("| %g | %.3f | %s | %.2f | %s |" % (t, sedfoam_u[i], " | ".join(u_ours),
                                              sedfoam_p[i], " | ".join(p_ours)))

fig, (ax_u, ax_p) = plt.subplots(1, 2, figsize=(12, 4.6))
styles = {"cell means": "-", "packed surface, cell-weight cap": "--"}
for name, (t, u, p) in computed.items():
    ax_u.plot(t, u, styles[name], color="C0", label="ours, " + name)
    ax_p.plot(t, p, styles[name], color="C0", label="ours, " + name)
ax_u.plot(times, sedfoam_u, "+", ms=9, mew=1.5, color="C3", label="SedFoam (read off its figure)")
ax_p.plot(times, sedfoam_p, "+", ms=9, mew=1.5, color="C3", label="SedFoam (read off its figure)")
if measurements:
    ax_u.plot(*measured_u, "o", ms=3, color="0.5", label=r"measured, $\phi_0$ = 0.592")
    ax_p.plot(*measured_p, "o", ms=3, color="0.5", label=r"measured, $\phi_0$ = 0.592")
ax_u.set_xlabel("time after the tilt (s)")
ax_u.set_ylabel("surface velocity (mm/s)")
ax_p.set_xlabel("time after the tilt (s)")
ax_p.set_ylabel("basal excess pore pressure (Pa)")
ax_p.axhline(0, color="gray", lw=0.5)
for ax in (ax_u, ax_p):
    ax.set_xlim(0, 620)
    ax.legend(fontsize=8)
fig.suptitle(r"Avalanche down 25$^\circ$ at $\phi_{pl,0}$ = 0.575, solid volume "
             "3.048 mm: ours and SedFoam's tutorial")
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote " + png)
