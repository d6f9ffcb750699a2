#!/usr/bin/python3
"""Where the basal suction of the near-critical avalanche layer with the
packed surface comes from (prm/verification/inclined_plane_avalanche.prm,
phi_pl,0 = 0.537, 'Packing surface/Cell closures = packed part', 'Packing
surface/Transport = sharp surface'): runs the layer to the end time (default
400 s) on 40, 20 and 80 rows, and on 20 rows with the trace of grains above the
surface tied to the fluid (masking drag up to phi = 0.1, 1e8 kg m^-3 s^-1),
and on 40 and 20 rows with the p_ss of the surface cell capped by the
linear profile to its surface ('Packing surface/Cell pressure cap = linear
profile'), and the loose layer (phi_pl,0 = 0.519) on 40 rows with the
cell-below cap, and prints, from the last field output, the balance of the mixture normal
to the bed in the rows of the layer: the solid pressure p_s = p_c + p_ss
(the rows below the surface cell are full, f = 1, and in the network,
w = 1) against the buoyant weight of the grains above the cell centre,
(rho_s - rho_f) g cos(theta) * int phi (half of the own cell), and the
excess pore pressure p, which should be the difference with its sign
reversed; and the state of the surface cell and of the trace above it.
Runs are kept in the work directory and reused when they reached the end
time.
  scripts/inclined_plane_avalanche_surface_balance.py [build/dilatant]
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
from scene_variant import AVALANCHE_STEPPING, PACKED_SURFACE, run_cached
from statistics_file import read_statistics

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
exe = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "dilatant")
end_time = float(sys.argv[2]) if len(sys.argv) > 2 else 400
work = sys.argv[3] if len(sys.argv) > 3 else os.path.join(
    root, "build", "inclined_plane_avalanche_surface_balance_runs")
scene = os.path.join(root, "prm", "verification", "inclined_plane_avalanche.prm")
weight_per_phi = (2500.0 - 1041.0) * 9.81 * math.cos(math.radians(25))  # Pa/m

common = {
    "Initial state/Initial plastic solid fraction": 0.537,
    "Time stepping/End time": "%g" % end_time,
    **AVALANCHE_STEPPING,
    "Field output/Time between field output": 100,
    **PACKED_SURFACE}
variants = {
    "40 rows": {},
    "20 rows": {"Geometry/Y repetitions": 20},
    "80 rows": {"Geometry/Y repetitions": 80},
    "20 rows, trace masked": {
        "Geometry/Y repetitions": 20,
        "Two-phase flow/Clear fluid/Masking solid fraction": 0.1,
        "Two-phase flow/Clear fluid/Masking drag coefficient": 1e8},
    "40 rows, linear-profile cap": {
        "Packing surface/Cell pressure cap": "linear profile"},
    "20 rows, linear-profile cap": {
        "Geometry/Y repetitions": 20,
        "Packing surface/Cell pressure cap": "linear profile"},
    "40 rows, loose layer": {
        "Initial state/Initial plastic solid fraction": 0.519},
}


def directory(name):
    return os.path.join(work, name.replace(", ", "_").replace(" ", "_").replace("-", "_"))


def run(name):
    run_cached(exe, scene, directory(name), dict(common, **variants[name]), end_time)


os.makedirs(work, exist_ok=True)
with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    list(pool.map(run, variants))

print("phi_pl,0 = 0.537 unless said, at t = %g s (the field output nearest to it)" % end_time)
print("| run | basal p (Pa) | p_s - weight in the layer's rows (Pa), bottom / below the surface cell "
      "| p there (Pa) | largest p + p_s - weight in those rows (Pa) | surface cell: phi, p (Pa) "
      "| the cell above: phi, u_s,y (m/s, 0 below phi = 1e-3), p (Pa) | u_s(4.7 mm) (m/s) |")
print("|---|---|---|---|---|---|---|---|")
for name in variants:
    out = directory(name)
    stats = read_statistics(os.path.join(out, "statistics"))
    at = np.argmin(abs(stats["Time (s)"] - end_time))
    last, last_time = output_at(out, end_time)
    if abs(last_time - end_time) > 0.1:
        sys.exit("%s: no field output near t = %g s" % (out, end_time))
    y, phi, p_c, p_ss, p, u_sy = cell_rows(last, [
        "solid_fraction", "contact_pressure", "shear_induced_pressure",
        "pore_pressure", "solid_velocity:1"]).T
    h = y[1] - y[0]
    above = weight_above_centres(phi, h, weight_per_phi)
    surface = np.nonzero(phi > 0.1)[0][-1]      # the top cell of the packing
    top = surface + 1                           # the trace above it, if any
    layer = np.arange(0, surface)               # full rows in the network
    excess = p_c + p_ss - above
    print("| %s | %.4f | %.4f / %.4f | %.4f / %.4f | %.1e | %.4f, %.4f | %.4f, %.1e, %.4f | %.4e |" % (
        name, stats["Pore pressure at (0.000175, 0) (Pa)"][at],
        excess[0], excess[surface - 1], p[0], p[surface - 1],
        np.max(abs(p[layer] + excess[layer])), phi[surface], p[surface],
        phi[top], u_sy[top] if phi[top] > 1e-3 else 0., p[top],
        stats["Solid velocity x at (0.000175, 0.0047) (m/s)"][at]))
