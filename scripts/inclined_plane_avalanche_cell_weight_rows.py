#!/usr/bin/python3
"""The avalanche (prm/verification/inclined_plane_avalanche.prm) with the
packed surface and 'Packing surface/Cell pressure cap = cell weight' on 20 rows,
for the loose (phi_pl,0 = 0.519) and the near-critical (0.537) layer, as
scripts/plot_inclined_plane_avalanche.py --packed-surface
--cell-weight-cap runs them on 40: prints the basal excess pore pressure
and u_s(4.7 mm) every 100 s, and at the end time the balance of the top
rows: p_s = p_c + p_ss against the buoyant weight above the cell centre of
the grains spread over their cells (half the own cell and all above), the
surface cell's mean solid pressure f p_ss against that weight (f =
phi/phi_e, phi_e from the cell below), and the pore pressure.
Runs are kept in the work directory and reused when they reached the end
time.
  scripts/inclined_plane_avalanche_cell_weight_rows.py [build/dilatant]
      [end time (s)] [work directory]
"""
import concurrent.futures
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dilatant_path  # noqa: F401
from dilatant_tools.fields import cell_rows, output_at, weight_above_centres
from scene_variant import AVALANCHE_STEPPING, SCENE_SURFACE, run_cached
from statistics_file import read_statistics

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
exe = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "dilatant")
end_time = float(sys.argv[2]) if len(sys.argv) > 2 else 800
work = sys.argv[3] if len(sys.argv) > 3 else os.path.join(
    root, "build", "inclined_plane_avalanche_cell_weight_20_rows_runs")
scene = os.path.join(root, "prm", "verification", "inclined_plane_avalanche.prm")
weight_per_phi = (2500.0 - 1041.0) * 9.81 * math.cos(math.radians(25))  # Pa/m
plastic_fractions = (0.519, 0.537)


def run(phi_pl):
    run_cached(exe, scene, os.path.join(work, "%g" % phi_pl), {
        "Geometry/Y repetitions": 20,
        "Initial state/Initial plastic solid fraction": "%g" % phi_pl,
        "Time stepping/End time": "%g" % end_time,
        **AVALANCHE_STEPPING,
        "Field output/Time between field output": "%g" % end_time,
        **SCENE_SURFACE}, end_time)


os.makedirs(work, exist_ok=True)
with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    list(pool.map(run, plastic_fractions))

times = np.arange(100, end_time + 1, 100)
print("20 rows, cell-weight cap: basal p (Pa), u_s(4.7 mm) (m/s)")
print("| phi_pl,0 | " + " | ".join("t = %g s" % t for t in times) + " |")
print("|---|" + "---|" * len(times))
for phi_pl in plastic_fractions:
    s = read_statistics(os.path.join(work, "%g" % phi_pl, "statistics"))
    t = s["Time (s)"]
    p = s["Pore pressure at (0.000175, 0) (Pa)"]
    u = s["Solid velocity x at (0.000175, 0.0047) (m/s)"]
    cells = []
    for time in times:
        i = np.argmin(abs(t - time))
        cells.append("%+.4f, %.4e" % (p[i], u[i]))
    print("| %g | %s |" % (phi_pl, " | ".join(cells)))

for phi_pl in plastic_fractions:
    out = os.path.join(work, "%g" % phi_pl)
    last, last_time = output_at(out, end_time)
    if abs(last_time - end_time) > 0.1:
        sys.exit("%s: no field output near t = %g s" % (out, end_time))
    y, phi, p_c, p_ss, p, u_sy = cell_rows(last, [
        "solid_fraction", "contact_pressure", "shear_induced_pressure",
        "pore_pressure", "solid_velocity:1"]).T
    h = y[1] - y[0]
    above = weight_above_centres(phi, h, weight_per_phi)
    surface = np.nonzero(phi > 0.1)[0][-1]
    # phi_e of the surface cell: phi + s (phi_below - phi), s = 1 - phi_above/phi.
    s_share = min(max(1 - phi[surface + 1] / phi[surface], 0), 1)
    phi_e = phi[surface] + s_share * max(phi[surface - 1] - phi[surface], 0)
    f = phi[surface] / phi_e
    print("\nphi_pl,0 = %g at t = %g s, rows from the top of the packing down:" % (phi_pl, last_time))
    print("| row | phi | p_s - weight (Pa) | p (Pa) |")
    print("|---|---|---|---|")
    print("| trace above | %.4f | | %+.4f (u_s,y %.1e m/s) |" % (
        phi[surface + 1], p[surface + 1], u_sy[surface + 1]))
    print("| surface cell | %.4f | f p_ss - weight: %+.4f (f = %.3f) | %+.4f |" % (
        phi[surface], f * p_ss[surface] + p_c[surface] - above[surface], f, p[surface]))
    for i in range(surface - 1, surface - 4, -1):
        print("| %d below | %.4f | %+.4f | %+.4f |" % (
            surface - i, phi[i], p_c[i] + p_ss[i] - above[i], p[i]))
