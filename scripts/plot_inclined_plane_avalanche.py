#!/usr/bin/python3
"""Early times of the submerged avalanche with dilatancy
(prm/verification/inclined_plane_avalanche.prm) for several initial
packings: runs the scene for each initial plastic fraction phi_pl,0 (the
layer settled normal to the bed at that phi_pl) to 'End time', and plots the
surface velocity (largest |u_s|) and the basal excess pore pressure.
  scripts/plot_inclined_plane_avalanche.py [build/dilatant] [end time] [png]
"""
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from statistics_file import read_statistics

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
exe = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "dilatant")
end_time = float(sys.argv[2]) if len(sys.argv) > 2 else 0.2
png = sys.argv[3] if len(sys.argv) > 3 else os.path.join(
    root, "doc", "verification", "inclined_plane_avalanche.png")
scene = os.path.join(root, "prm", "verification", "inclined_plane_avalanche.prm")

fig, (ax_u, ax_p) = plt.subplots(1, 2, figsize=(10, 4))
print("| phi_pl,0 | phi_o | u_s at t_end (m/s) | basal p at t_end (Pa) | steps | step cuts |")
print("|---|---|---|---|---|---|")
with tempfile.TemporaryDirectory() as work:
    for phi_pl in (0.52, 0.54, 0.555, 0.57):
        out = os.path.join(work, "%g" % phi_pl)
        prm = os.path.join(work, "%g.prm" % phi_pl)
        with open(prm, "w") as f:
            f.write("include %s\n" % scene)
            f.write("set Output directory = %s\n" % out)
            f.write("subsection Initial state\n  set Initial plastic solid fraction = %g\nend\n" % phi_pl)
            f.write("subsection Time stepping\n  set End time = %g\nend\n" % end_time)
            f.write("subsection Field output\n  set Time between field output = %g\nend\n" % end_time)
        log = subprocess.run([exe, prm], check=True, capture_output=True, text=True).stdout
        phi_o = [l for l in log.splitlines() if l.startswith("Lithostatic")][0].split("phi_o = ")[1].split()[0]
        cuts = log.count("repeating it with")
        s = read_statistics(os.path.join(out, "statistics"))
        t = s["Time (s)"]
        u = s["Max solid speed (m/s)"]
        p = s["Pore pressure at (0.000175, 0) (Pa)"]
        label = r"$\phi_{pl,0}$ = %g, $\phi_o$ = %s" % (phi_pl, phi_o)
        ax_u.plot(t, 1e3 * u, label=label)
        ax_p.plot(t, p, label=label)
        print("| %g | %s | %.3e | %.3f | %d | %d |" % (phi_pl, phi_o, u[-1], p[-1], len(t) - 1, cuts))
ax_u.set_xlabel("time (s)")
ax_u.set_ylabel("surface velocity, max |u_s| (mm/s)")
ax_u.legend(fontsize=8)
ax_p.axhline(0, color="gray", lw=0.5)
ax_p.set_xlabel("time (s)")
ax_p.set_ylabel("basal excess pore pressure (Pa)")
fig.suptitle(r"Avalanche down 25$^\circ$ with dilatancy ($\phi_c$ = 0.585): early times")
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote " + png)
