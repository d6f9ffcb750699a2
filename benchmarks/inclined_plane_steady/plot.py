#!/usr/bin/python3
"""Steady dense flow down a 25 degree slope (prm/verification/
inclined_plane_steady.prm): runs the scene on 20, 40, 80 (the scene's own)
and 160 rows of cells, plots the solid velocity per row against the
analytic mu(I_v) profile and prints the surface velocity per mesh.
  benchmarks/inclined_plane_steady/plot.py [build/dilatant] [png]
"""
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from dilatant_tools.avalanche import SteadyFlow
from dilatant_tools.parameters import read_entries

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
exe = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "dilatant")
png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(
    root, "doc", "verification", "inclined_plane_steady.png")
scene = os.path.join(root, "prm", "verification", "inclined_plane_steady.prm")

scene_entries = read_entries(scene)
tank_height = float(scene_entries["Geometry/Tank height"])
runs = []
with tempfile.TemporaryDirectory() as work:
    for rows in (20, 40, 80, 160):
        columns = max(rows // 20, 1)
        width = tank_height / rows * columns
        out = os.path.join(work, str(rows))
        prm = os.path.join(work, "%d.prm" % rows)
        with open(prm, "w") as f:
            f.write("include %s\n" % scene)
            f.write("set Output directory = %s\n" % out)
            f.write("subsection Geometry\n  set Tank length = %.12g\n  set Column length = %.12g\n"
                    "  set X repetitions = %d\n  set Y repetitions = %d\nend\n"
                    % (width, width, columns, rows))
        log = subprocess.run([exe, prm], check=True, capture_output=True, text=True).stdout
        data = np.loadtxt(os.path.join(out, "solid_fraction_rows.txt"))
        error = [l for l in log.splitlines() if "reference:" in l][-1].split("u_s ")[1].split(",")[0]
        runs.append((rows, data, float(error)))
    # The layer: phi = phi_pl,0 (a stiff linear contact law) over the column's height.
    flow = SteadyFlow(os.path.join(work, "20", "parameters.prm"))
    entries = read_entries(os.path.join(work, "20", "parameters.prm"))
    phi = float(entries["Initial state/Initial plastic solid fraction"])
    h = float(entries["Geometry/Column height"])
u_surface = flow.surface_velocity(phi, h)
print("I_v = %.6g, analytic u_surface = %.6g m/s" % (flow.viscous_number, u_surface))

print("| rows | cell (um) | u_surface (m/s) | relative to analytic | scaled RMS error of u_s |")
print("|---|---|---|---|---|")
for rows, data, error in runs:
    top = np.interp(h, data[:, 0], data[:, 5])
    print("| %d | %.1f | %.5g | %+.2f %% | %.2e |"
          % (rows, 1e6 * tank_height / rows, top, 100 * (top / u_surface - 1), error))

fig, ax = plt.subplots(figsize=(5.5, 4.5))
y = np.linspace(0, h, 200)
ax.plot(1e3 * u_surface * (2 * y / h - (y / h) ** 2), 1e3 * y, "k-", label=r"analytic, $\mu(I_v) = \tan\theta$")
for (rows, data, error), marker in zip(runs, "s^ox"):
    ax.plot(1e3 * data[:, 5], 1e3 * data[:, 0], marker, ms=3, mfc="none", label="%d rows" % rows)
ax.axhline(1e3 * h, color="gray", lw=0.5)
ax.set_xlabel(r"solid velocity $u_s$ (mm/s)")
ax.set_ylabel("height above the bed (mm)")
ax.set_title(r"Steady flow down 25$^\circ$, $I_v$ = %.3g" % flow.viscous_number, fontsize=10)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote " + png)
