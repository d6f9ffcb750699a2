#!/usr/bin/python3
"""The lithostatic initial columns of the dense and loose Rondon scenes:
runs the executable for t = 0 only (Column profile = lithostatic) and plots
phi and p_c against height from the lithostatic_column.txt it writes.
  benchmarks/lithostatic_column/plot.py [build/dilatant] [doc/verification/lithostatic_columns.png]
"""
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
exe = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "build", "dilatant")
png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(
    root, "doc", "verification", "lithostatic_columns.png")

# The paper's initial plastic fractions and column heights (Rondon et al.).
cases = [("dense", "prm/rondon_dense.prm", 0.609), ("loose", "prm/rondon_loose.prm", 0.54)]

fig, (ax_phi, ax_p) = plt.subplots(1, 2, figsize=(9, 4), sharey=True)
with tempfile.TemporaryDirectory() as work:
    for name, scene, phi_pl in cases:
        prm = os.path.join(work, name + ".prm")
        with open(prm, "w") as f:
            f.write("include %s\n" % os.path.join(root, scene))
            f.write("set Output directory = %s\n" % os.path.join(work, name))
            f.write("subsection Initial state\n  set Column profile = lithostatic\n")
            f.write("  set Initial plastic solid fraction = %g\nend\n" % phi_pl)
            f.write("subsection Time stepping\n  set End time = 0\nend\n")
        log = subprocess.run([exe, prm], check=True, capture_output=True, text=True).stdout
        line = [l for l in log.splitlines() if l.startswith("Lithostatic column")][0]
        print(name + ": " + line)
        data = np.loadtxt(os.path.join(work, name, "lithostatic_column.txt"))
        mean = line.split("phi_o = ")[1].split()[0]
        ax_phi.plot(data[:, 2], 100 * data[:, 1],
                    label=r"%s: $\phi_{pl,0}$ = %g, $\phi_o$ = %s" % (name, phi_pl, mean))
        ax_p.plot(data[:, 3], 100 * data[:, 1], label=name)
ax_phi.set_xlabel(r"solid fraction $\phi$")
ax_phi.set_ylabel("height above the bottom (cm)")
ax_phi.legend(fontsize=8)
ax_p.set_xlabel(r"contact pressure $p_c$ (Pa)")
ax_p.legend(fontsize=8)
fig.suptitle("Lithostatic initial columns, E = 100 Pa (contact pressure carries the buoyant weight)")
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote " + png)
