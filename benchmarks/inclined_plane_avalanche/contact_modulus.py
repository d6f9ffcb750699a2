#!/usr/bin/python3
"""The two loose packings of Pailha et al. (2008), phi_0 = 0.562 and 0.568,
with the scene's soft contact modulus (E = 0.2 Pa, the value of Montella et
al. 2021) and with a stiff one (E = 100 Pa, the reference paper's value for
the Rondon columns), against the measured series.

With E = 0.2 Pa the settled layer spans 0.05 in phi from its surface to its
bed, so that the lower part of a loose layer is already near phi_inf; with
E = 100 Pa the layer of the same mean phi_o is nearly uniform. For each E
and phi_0 the script finds phi_pl,0 with phi_o = phi_0 (as
benchmarks/inclined_plane_avalanche/compare_with_measurements.py does), runs the
scene to 150 s (the end of the measured loose series) with the steps of the
long avalanche runs, prints a table against the measured values and writes
a PNG.

  benchmarks/inclined_plane_avalanche/contact_modulus.py [surface flags]
      MEASUREMENTS [build/dilatant] [png] [work directory]

MEASUREMENTS: the directory of the measured series (see
python/dilatant_tools/measurements.py). The surface flags of
benchmarks/inclined_plane_avalanche/plot.py (--help lists them) choose the
reading of the surface; without one the scene's. Runs are kept in the
work directory and reused (dilatant_tools.variants.run_cached).
"""
import concurrent.futures
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from dilatant_tools.measurements import read_measurements
from dilatant_tools.avalanche import AVALANCHE_STEPPING, surface_variant
from dilatant_tools.statistics import read_statistics
from dilatant_tools.variants import plastic_fraction_for, run_cached

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
surface_entries, suffix, surface_label, args = surface_variant(sys.argv[1:], __doc__)
if len(args) < 1:
    sys.exit(__doc__)
measured = read_measurements(args[0])
exe = args[1] if len(args) > 1 else os.path.join(root, "build", "dilatant")
png = args[2] if len(args) > 2 else os.path.join(
    root, "doc", "validation", "inclined_plane_avalanche_contact_modulus%s.png" % suffix)
work = args[3] if len(args) > 3 else os.path.join(
    root, "build", "inclined_plane_avalanche_contact_modulus%s_runs" % suffix)
scene = os.path.join(root, "prm", "verification", "inclined_plane_avalanche.prm")
end_time = 150
packings = [0.562, 0.568]
moduli = [0.2, 100]
for phi_0 in packings:
    if phi_0 not in measured:
        sys.exit("%s: no series of phi_0 = %g" % (args[0], phi_0))

cases = [(phi_0, E) for phi_0 in packings for E in moduli]
plastic = {}
for phi_0, E in cases:
    entries = {"Granular rheology/Contact modulus": E}
    plastic[phi_0, E] = plastic_fraction_for(
        exe, scene, os.path.join(work, "phi_o_E%g" % E), phi_0, entries)


def directory(phi_0, E):
    return os.path.join(work, "%g_E%g" % (phi_0, E))


def run(case):
    phi_0, E = case
    run_cached(exe, scene, directory(phi_0, E), {
        "Granular rheology/Contact modulus": E,
        "Initial state/Initial plastic solid fraction": "%g" % plastic[case],
        "Time stepping/End time": end_time,
        **AVALANCHE_STEPPING,
        "Field output/Time between field output": end_time,
        **surface_entries}, end_time)


with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    list(pool.map(run, cases))

times = [1, 10, 25, 50, 100, 150]


def at(ts, vs, t):
    return "%.3g" % np.interp(t, ts, vs) if ts[0] <= t <= ts[-1] else "–"


print("| phi_0 | E (Pa) | phi_pl,0 | settled phi, surface → bed | step cuts | " +
      " | ".join("u (mm/s) at %g s" % t for t in times) + " |")
print("|---|---|---|---|---|" + "---|" * len(times))
rows_p = []
fig, (ax_u, ax_p) = plt.subplots(1, 2, figsize=(12, 4.6))
colors = {0.562: "C3", 0.568: "C0"}
styles = {0.2: "-", 100: "--"}
for phi_0 in packings:
    (tv, v), (tp, p) = measured[phi_0]
    print("| %.3f | measured | | | | " % phi_0 +
          " | ".join(at(tv, v, t) for t in times) + " |")
    rows_p.append("| %.3f | measured | " % phi_0 + " | ".join(at(tp, p, t) for t in times) + " |")
    ax_u.plot(tv, v, "o", ms=3.5, color=colors[phi_0])
    ax_p.plot(tp, p, "o", ms=3.5, color=colors[phi_0],
              label=r"measured, $\phi_0$ = %.3f" % phi_0)
    for E in moduli:
        out = directory(phi_0, E)
        log = open(out + ".log").read()
        column = re.search(r"Lithostatic column: phi ([0-9.]+) at the top to ([0-9.]+) at the bottom", log)
        s = read_statistics(os.path.join(out, "statistics"))
        t = s["Time (s)"]
        u = 1e3 * s["Solid velocity x at (0.000175, 0.0047) (m/s)"]
        pb = s["Pore pressure at (0.000175, 0) (Pa)"]
        print("| %.3f | %g | %g | %.4f → %.4f | %d | " % (
            phi_0, E, plastic[phi_0, E], float(column.group(1)), float(column.group(2)),
            log.count("repeating it with")) + " | ".join(at(t, u, x) for x in times) + " |")
        rows_p.append("| %.3f | %g | " % (phi_0, E) + " | ".join(at(t, pb, x) for x in times) + " |")
        label = r"$\phi_0$ = %.3f, E = %g Pa" % (phi_0, E)
        ax_u.plot(t, u, styles[E], color=colors[phi_0], label=label)
        ax_p.plot(t, pb, styles[E], color=colors[phi_0], label=label)
print()
print("| phi_0 | E (Pa) | " + " | ".join("basal p (Pa) at %g s" % t for t in times) + " |")
print("|---|---|" + "---|" * len(times))
print("\n".join(rows_p))

ax_u.set_xlabel("time (s)")
ax_u.set_ylabel("surface velocity (mm/s)")
ax_p.set_xlabel("time (s)")
ax_p.set_ylabel("basal excess pore pressure (Pa)")
ax_p.axhline(0, color="gray", lw=0.5)
for ax in (ax_u, ax_p):
    ax.set_xlim(0, end_time)
    ax.legend(fontsize=8)
fig.suptitle("Loose avalanches: measured (points, Pailha et al. 2008) and computed "
             "with a soft and a stiff contact law (lines)\n" + surface_label)
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote " + png)
