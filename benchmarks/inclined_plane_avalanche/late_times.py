#!/usr/bin/python3
"""Late times of the avalanche with the packed surface and the cell-weight
cap (Packing surface/Cell closures = packed part, Packing surface/Transport = sharp
surface, Packing surface/Cell pressure cap = cell weight): the two densest
packings (phi_pl,0 = 0.566, 0.575) on 40 rows to 2400 s, and the
near-critical one (0.537) on 80 rows to 1000 s. Prints, at chosen times,
u_s(4.7 mm) against the analytic surface velocity of the layer, the basal
excess pore pressure and the largest contact pressure in the layer.

  benchmarks/inclined_plane_avalanche/late_times.py [build/dilatant] [work directory]

The runs take 1 to 2 hours each (two at a time); they are kept in the work
directory (default build/inclined_plane_avalanche_cell_weight_late_runs)
and reused once they have reached their end time.
"""
import concurrent.futures
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from dilatant_tools.avalanche import AVALANCHE_STEPPING, SCENE_SURFACE, SteadyFlow
from dilatant_tools.statistics import read_statistics
from dilatant_tools.variants import run_cached

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
args = sys.argv[1:]
exe = args[0] if len(args) > 0 else os.path.join(root, "build", "dilatant")
work = args[1] if len(args) > 1 else os.path.join(
    root, "build", "inclined_plane_avalanche_cell_weight_late_runs")
scene = os.path.join(root, "prm", "verification", "inclined_plane_avalanche.prm")
surface = dict(SCENE_SURFACE)

# name: (phi_pl,0, rows, end time (s), time between field output (s))
cases = {"0.566": (0.566, 40, 2400, 400),
         "0.575": (0.575, 40, 2400, 400),
         "0.537, 80 rows": (0.537, 80, 1000, 200)}
times = [400, 600, 800, 1000, 1200, 1400, 1600, 2000, 2400]

# Compared with u_s(4.7 mm) as on the verification page (at 4.7 mm the
# half-parabola is 0.4 % below u_surface).


def directory(name):
    return os.path.join(work, name.replace(", ", "_").replace(" ", "_"))


def run(name):
    phi_pl, rows, end_time, output = cases[name]
    run_cached(exe, scene, directory(name), {
        "Initial state/Initial plastic solid fraction": phi_pl,
        "Geometry/Y repetitions": rows,
        "Time stepping/End time": end_time,
        **AVALANCHE_STEPPING,
        "Field output/Time between field output": output,
        **surface}, end_time)


os.makedirs(work, exist_ok=True)
with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    list(pool.map(run, cases))

print("u_s(4.7 mm) (m/s) and its deviation from the analytic u_surface; "
      "basal excess pore pressure (Pa); largest contact pressure (Pa):\n")
print("| run | analytic u_surface (m/s) | " +
      " | ".join("t = %g s" % t for t in times) + " |")
print("|---|---|" + "---|" * len(times))
for name in cases:
    s = read_statistics(os.path.join(directory(name), "statistics"))
    t = s["Time (s)"]
    u = s["Solid velocity x at (0.000175, 0.0047) (m/s)"]
    p = s["Pore pressure at (0.000175, 0) (Pa)"]
    p_c = s["Max contact pressure (Pa)"]
    flow = SteadyFlow(os.path.join(directory(name), "parameters.prm"))
    _, steady = flow.steady_layer(s["Solid volume per unit width (m^2)"][0])
    cells = []
    for at in times:
        if at > t[-1] * (1 + 1e-12):
            cells.append("–")
            continue
        i = np.argmin(abs(t - at))
        cells.append("%.4e (%+.1f %%), %+.3f, %.3f" % (
            u[i], 100 * (u[i] / steady - 1), p[i], p_c[i]))
    print("| %s | %.4e | %s |" % (name, steady, " | ".join(cells)))
