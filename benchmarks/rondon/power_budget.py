#!/usr/bin/python3
"""The power budget of a run ('Two-phase flow/Report power budget = true')
integrated over windows of time: the energy each term of the flow equations
gave or took (J per metre of width), and the kinetic energy at the end of
each window.

    benchmarks/rondon/power_budget.py RUN [T0,T1,T2,...]

RUN is the run's 'Output directory'; the windows' edges (s) default to
0, 0.5, 1, 2, 3, ... up to the run's end. Prints a Markdown table: the
weight's work, its part on the solid velocity without face flux (all cells;
cells without solid pressure), the work of the contact pressure (on face
fluxes; without), the dissipation (viscous and drag), the inertia term and
the residual of the balance."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import numpy as np  # noqa: E402

from dilatant_tools.statistics import read_csv  # noqa: E402

COLUMNS = [("weight", "Power of the weight (W/m)"),
           ("weight without face flux", "Power of the weight without face flux (W/m)"),
           ("of it without solid pressure",
            "Power of the weight without face flux in cells without solid pressure (W/m)"),
           ("contact pressure, face fluxes", "Contact pressure power on face fluxes (W/m)"),
           ("contact pressure, without", "Contact pressure power without face flux (W/m)"),
           ("solid viscous", "Solid viscous dissipation (W/m)"),
           ("fluid viscous", "Fluid viscous dissipation (W/m)"),
           ("drag", "Drag dissipation (W/m)"),
           ("inertia", "Inertia power (W/m)"),
           ("residual", "Power balance residual (W/m)")]


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    s = read_csv(os.path.join(sys.argv[1], "statistics.csv"))
    t, dt = s["Time (s)"], s["Time step size (s)"]
    if len(sys.argv) == 3:
        edges = [float(x) for x in sys.argv[2].split(",")]
    else:
        edges = [0, 0.5] + list(np.arange(1, np.ceil(t[-1]) + 1))
    print("| window (s) | " + " | ".join(name for name, _ in COLUMNS) +
          " | kinetic energy at its end |")
    print("|---" * (len(COLUMNS) + 2) + "|")
    for a, b in zip(edges[:-1], edges[1:]):
        # Each row's power holds over the step that ends at its time.
        inside = (t > a) & (t <= b)
        if not inside.any():
            continue
        work = [np.sum(s[column][inside] * dt[inside]) for _, column in COLUMNS]
        kinetic = s["Kinetic energy (J/m)"][inside][-1]
        print("| %g–%g | " % (a, b) + " | ".join("%.3g" % w for w in work) +
              " | %.3g |" % kinetic)


if __name__ == "__main__":
    main()
