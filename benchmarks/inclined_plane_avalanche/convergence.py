#!/usr/bin/python3
"""Mesh and time-step sensitivity of the dense avalanche
(prm/verification/inclined_plane_avalanche.prm at phi_pl,0 = 0.566, phi_o =
0.585): runs it to the end time on 20, 40 (the scene's) and 80 rows of cells
at steps of up to 0.01 s, and on 40 rows at steps of up to 0.05 and 0.0025
s, and prints the surface velocity (probe at y = 4.7 mm) and the basal
excess pore pressure at the end.
  benchmarks/inclined_plane_avalanche/convergence.py [surface flags]
      [--mesh-only] [build/dilatant] [end time (s)] [largest step of the mesh series (s)]

The surface flags are those of benchmarks/inclined_plane_avalanche/plot.py
(--help lists them); without one the runs read the surface as the scene
does. With --mesh-only the two runs at other steps are left out.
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
mesh_only = "--mesh-only" in args
args = [a for a in args if a != "--mesh-only"]
if any(a.startswith("--") for a in args):
    sys.exit(__doc__)
exe = args[0] if len(args) > 0 else os.path.join(root, "build", "dilatant")
end_time = float(args[1]) if len(args) > 1 else 5
mesh_step = float(args[2]) if len(args) > 2 else 0.01
variants = [(20, mesh_step), (40, mesh_step), (80, mesh_step)]
if not mesh_only:
    variants += [(40, 0.05), (40, 0.0025)]
scene = os.path.join(root, "prm", "verification", "inclined_plane_avalanche.prm")

print("| rows | largest step (s) | u_s(4.7 mm) at %g s (m/s) | basal p at %g s (Pa) | "
      "steps | step cuts |" % (end_time, end_time))
print("|---|---|---|---|---|---|")
with tempfile.TemporaryDirectory() as work:
    for rows, step in variants:
        name = "%d_%g" % (rows, step)
        out = os.path.join(work, name)
        prm = os.path.join(work, name + ".prm")
        width, middle = 2 * 0.007 / rows, 0.007 / rows
        write_variant(prm, scene, out, {
            "Geometry/X repetitions": 2,
            "Geometry/Y repetitions": rows,
            "Geometry/Tank length": "%.12g" % width,
            "Geometry/Column length": "%.12g" % width,
            "Initial state/Initial plastic solid fraction": 0.566,
            "Two-phase flow/Maximum nonlinear iterations": 25,
            "Probes/Pore pressure points": "%.12g, 0" % middle,
            "Probes/Solid velocity points": "%.12g, 0.0047" % middle,
            "Time stepping/End time": "%g" % end_time,
            "Time stepping/Time step": "%g" % step,
            "Time stepping/Maximum step cuts": 8,
            "Field output/Time between field output": "%g" % end_time,
            **surface})
        log = subprocess.run([exe, prm], check=True, capture_output=True, text=True).stdout
        s = read_statistics(os.path.join(out, "statistics"))
        u = [v for k, v in s.items() if k.startswith("Solid velocity x at")][0]
        p = [v for k, v in s.items() if k.startswith("Pore pressure at")][0]
        print("| %d | %g | %.4e | %.4f | %d | %d |"
              % (rows, step, u[-1], p[-1], len(s["Time (s)"]) - 1,
                 log.count("repeating it with")))
