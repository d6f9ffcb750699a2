#!/usr/bin/python3
"""The lithostatic bed at rest (prm/verification/lithostatic_rest.prm) over a
long run: runs the scene to 'End time' (default 600 s) and plots phi per row
of cells against the lithostatic profile it started from, and the largest
solid speed and change of phi over time.
  benchmarks/lithostatic_rest/plot.py [build/dilatant] [end time] [png]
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
from dilatant_tools.statistics import read_statistics

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
exe = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "dilatant")
end_time = float(sys.argv[2]) if len(sys.argv) > 2 else 600.0
png = sys.argv[3] if len(sys.argv) > 3 else os.path.join(
    root, "doc", "verification", "lithostatic_rest.png")

with tempfile.TemporaryDirectory() as work:
    prm = os.path.join(work, "rest.prm")
    with open(prm, "w") as f:
        f.write("include %s\n" % os.path.join(root, "prm", "verification", "lithostatic_rest.prm"))
        f.write("set Output directory = %s\n" % os.path.join(work, "out"))
        f.write("subsection Time stepping\n  set End time = %g\n  set Time step = 2\nend\n" % end_time)
        f.write("subsection Field output\n  set Time between field output = %g\nend\n" % end_time)
    subprocess.run([exe, prm], check=True, capture_output=True, text=True)
    column = np.loadtxt(os.path.join(work, "out", "lithostatic_column.txt"))
    rows = np.loadtxt(os.path.join(work, "out", "solid_fraction_rows.txt"))
    stats = read_statistics(os.path.join(work, "out", "statistics"))

# The profile is given against height above the bottom (column 1).
order = np.argsort(column[:, 1])
height, profile = column[order, 1], column[order, 2]
bed = rows[:, 0] < height.max()
expected = np.interp(rows[bed, 0], height, profile)
deviation = np.abs(rows[bed, 1] - expected).max()
spread = (rows[bed, 3] - rows[bed, 2]).max()
t = stats["Time (s)"]
speed = stats["Max solid speed (m/s)"]
change = stats["Largest change of phi since t = 0"]
print("t_end = %g s, steps %d" % (t[-1], len(t) - 1))
print("max |phi - phi_ODE| over the bed rows at t_end: %.3e (spread within a row %.1e)"
      % (deviation, spread))
print("max |u_s| after t = 0: %.3e m/s, at t_end %.3e m/s" % (speed[1:].max(), speed[-1]))
print("largest change of phi since t = 0: %.3e" % change.max())

fig, (ax_phi, ax_t) = plt.subplots(1, 2, figsize=(10, 4))
ax_phi.plot(profile, 100 * height, "k-", label="lithostatic ODE")
ax_phi.plot(rows[bed, 1], 100 * rows[bed, 0], "o", ms=3, mfc="none",
            label="cells at t = %g s" % t[-1])
ax_phi.set_xlabel(r"solid fraction $\phi$")
ax_phi.set_ylabel("height above the bottom (cm)")
ax_phi.set_title(r"max $|\phi - \phi_{ODE}|$ = %.1e" % deviation, fontsize=9)
ax_phi.legend(fontsize=8)
ax_t.semilogy(t[1:], speed[1:], label=r"max $|u_s|$ (m/s)")
ax_t.semilogy(t[1:], np.maximum(change[1:], 1e-20), label=r"max $|\phi - \phi(t=0)|$")
ax_t.axhline(2e-4, color="gray", ls=":", lw=1)
ax_t.text(0, 2.3e-4, "Darcy settling velocity", ha="left", va="bottom", fontsize=7)
ax_t.axhline(1e-4, color="gray", ls="--", lw=1)
ax_t.text(0, 0.8e-4, r"bound on $|\Delta\phi|$", ha="left", va="top", fontsize=7)
ax_t.set_xlabel("time (s)")
ax_t.set_ylim(1e-11, 1e-3)
ax_t.legend(fontsize=8, loc="center right")
fig.suptitle("Dense Rondon column at rest (E = 100 Pa, 1 mm cells): contact pressure carries the weight")
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote " + png)
