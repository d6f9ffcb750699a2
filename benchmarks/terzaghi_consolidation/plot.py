#!/usr/bin/python3
"""Consolidation of a layer under its own weight against Terzaghi's series
(prm/verification/terzaghi_consolidation.prm): runs the scene on three
meshes (cells 2.5, 1.25, 0.625 mm; the scene's own mesh is the middle one),
plots the pore pressure at the three probes against the series, and prints
the scaled errors of the reference-solution check per mesh.
  benchmarks/terzaghi_consolidation/plot.py [build/dilatant] [png]
"""
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from dilatant_tools.statistics import read_statistics
import dilatant_tools.terzaghi as series

root = os.path.dirname(os.path.dirname(here))
exe = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "dilatant")
png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(
    root, "doc", "verification", "terzaghi_consolidation.png")
scene = os.path.join(root, "prm", "verification", "terzaghi_consolidation.prm")

meshes = [(2, 24, "2.5 mm"), (4, 48, "1.25 mm"), (8, 96, "0.625 mm")]
results = []
with tempfile.TemporaryDirectory() as work:
    for nx, ny, name in meshes:
        out = os.path.join(work, "%d" % ny)
        prm = os.path.join(work, "%d.prm" % ny)
        with open(prm, "w") as f:
            f.write("include %s\n" % scene)
            f.write("set Output directory = %s\n" % out)
            f.write("subsection Geometry\n  set X repetitions = %d\n  set Y repetitions = %d\nend\n"
                    % (nx, ny))
        subprocess.run([exe, prm], check=True, capture_output=True, text=True)
        results.append((name, read_statistics(os.path.join(out, "statistics"))))

print("| cells | max p error | p error at t = 1 s | max u_s error | u_s error at t = 1 s |")
print("|---|---|---|---|---|")
for name, s in results:
    p = s["Pore pressure error (scaled)"]
    u = s["Solid velocity error (scaled)"]
    print("| %s | %.2e | %.2e | %.2e | %.2e |" % (name, p.max(), p[-1], u.max(), u[-1]))

fig, ax = plt.subplots(figsize=(7, 4.5))
t = np.linspace(0, 1, 201)
probes = [("Pore pressure at (0.0025, 0) (Pa)", 0.0, "base"),
          ("Pore pressure at (0.0025, 0.025) (Pa)", 0.025, "mid-depth"),
          ("Pore pressure at (0.0025, 0.0375) (Pa)", 0.0375, "quarter depth")]
styles = {"2.5 mm": "s", "1.25 mm": "o", "0.625 mm": "x"}
for column, y, label in probes:
    line, = ax.plot(t, [series.pressure(series.H - y, ti) for ti in t], "-",
                    label="Terzaghi series, " + label)
    for name, s in results:
        ax.plot(s["Time (s)"][::2], s[column][::2], styles[name], ms=4, mfc="none",
                color=line.get_color(), label=("computed, %s cells" % name) if y == 0 else None)
ax.set_xlabel("time (s)")
ax.set_ylabel("excess pore pressure (Pa)")
ax.set_title("Self-weight consolidation, M = 1e6 Pa, c_v = %.3g m$^2$/s, dt = 0.02 s"
             % series.c_v, fontsize=10)
ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote " + png)
