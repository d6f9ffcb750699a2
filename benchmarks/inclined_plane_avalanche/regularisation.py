#!/usr/bin/python3
"""Sensitivity of the dense avalanche (prm/verification/
inclined_plane_avalanche.prm, phi_pl,0 = 0.57) to the shear-rate
regularisation lambda_r of the frictional viscosity: runs the scene to
0.2 s at its 10 ms steps for several lambda_r and prints the surface
velocity, the basal pore pressure, the number of steps, step cuts and
Newton iterations.
  benchmarks/inclined_plane_avalanche/regularisation.py [surface flags] [build/dilatant]
The surface flags are those of benchmarks/inclined_plane_avalanche/plot.py
(--help lists them); without one the runs read the surface as the scene
does.
"""
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from dilatant_tools.avalanche import surface_variant
from dilatant_tools.statistics import read_statistics
from dilatant_tools.variants import write_variant

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
surface, _, _, args = surface_variant(sys.argv[1:], __doc__)
exe = args[0] if args else os.path.join(root, "build", "dilatant")
scene = os.path.join(root, "prm", "verification", "inclined_plane_avalanche.prm")

print("| lambda_r (1/s) | u_s(4.7 mm) at 0.2 s (m/s) | basal p at 0.2 s (Pa) | steps | "
      "step cuts | Newton iterations |")
print("|---|---|---|---|---|---|")
with tempfile.TemporaryDirectory() as work:
    for regularisation in ("1e-6", "1e-5", "1e-4", "1e-3", "1e-2"):
        out = os.path.join(work, regularisation)
        prm = os.path.join(work, regularisation + ".prm")
        write_variant(prm, scene, out, {
            "Granular rheology/Shear rate regularization": regularisation,
            "Time stepping/End time": 0.2,
            **surface})
        log = subprocess.run([exe, prm], check=True, capture_output=True, text=True).stdout
        s = read_statistics(os.path.join(out, "statistics"))
        print("| %s | %.4e | %.4f | %d | %d | %d |"
              % (regularisation, s["Solid velocity x at (0.000175, 0.0047) (m/s)"][-1],
                 s["Pore pressure at (0.000175, 0) (Pa)"][-1], len(s["Time (s)"]) - 1,
                 log.count("repeating it with"), int(sum(s["Nonlinear iterations"]))))
