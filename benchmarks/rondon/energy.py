#!/usr/bin/python3
"""Energy check of a run: at every field output, the potential energy the
grains have released since t = 0 and the kinetic energy of both phases
(J per metre of width).

    benchmarks/rondon/energy.py RUN_DIRECTORY [EVERY]

The released energy is sum_K phi_K (rho_s - rho_f) g y_K |K| at t = 0
minus now (y_K the cell centre; gravity along -y, 'Materials/Slope angle'
0); the kinetic energy is the integral of rho_s phi |u_s|^2 / 2 +
rho_f (1 - phi) |u_f|^2 / 2, by Simpson's rule on each cell's 3 x 3
output points. Friction, drag and viscosity only dissipate and an open
top at zero pressure and traction does no work, so the kinetic energy
must stay below the released energy. EVERY prints every EVERY-th output
(default 1). Needs Debian's python3-meshio."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import numpy as np  # noqa: E402

from dilatant_tools import fields  # noqa: E402
from dilatant_tools.parameters import read_entries  # noqa: E402


def energies(pvtu, rho_s, rho_f, g):
    """(grain potential energy, kinetic energy) of one field output."""
    meshes = fields.pieces(pvtu)
    points = np.vstack([m.points for m in meshes]).reshape(-1, 9, 3)
    data = {k: np.concatenate([m.point_data[k] for m in meshes]) for k in meshes[0].point_data}
    phi = data["solid_fraction"][4::9]
    area = np.ptp(points[:, :, 0], axis=1) * np.ptp(points[:, :, 1], axis=1)
    weights = np.outer([1, 4, 1], [1, 4, 1]).ravel() / 36.
    u_s = data["solid_velocity"][:, :2].reshape(-1, 9, 2)
    u_f = data["fluid_velocity"][:, :2].reshape(-1, 9, 2)
    kinetic = 0.5 * area * ((rho_s * phi[:, None] * (u_s ** 2).sum(2)
                             + rho_f * (1 - phi)[:, None] * (u_f ** 2).sum(2)) * weights).sum(1)
    potential = (phi * (rho_s - rho_f) * g * points[:, 4, 1] * area).sum()
    return potential, kinetic.sum()


def main():
    run = sys.argv[1]
    every = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    entries = read_entries(run + "/parameters.prm")
    if float(entries["Materials/Slope angle"]) != 0:
        sys.exit("energy.py: gravity must point along -y ('Materials/Slope angle = 0')")
    rho_s = float(entries["Materials/Solid density"])
    rho_f = float(entries["Materials/Fluid density"])
    g = float(entries["Materials/Gravitational acceleration"])
    start = None
    print("time (s)  released potential energy (J/m)  kinetic energy (J/m)")
    for k, (t, pvtu) in enumerate(fields.outputs(run)):
        if k % every:
            continue
        potential, kinetic = energies(pvtu, rho_s, rho_f, g)
        start = potential if start is None else start
        print("%8.3f  %.4f  %.4f" % (t, start - potential, kinetic))


if __name__ == "__main__":
    main()
