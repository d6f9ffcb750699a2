#!/usr/bin/python3
"""The submerged avalanche (prm/verification/inclined_plane_avalanche.prm)
against measured time series of the surface velocity and the basal excess
pore pressure for several initial packings phi_0 (Pailha, Nicolas &
Pouliquen 2008, Phys. Fluids 20, 111701; h = 4.9 mm, 25 degrees).

The measurements are not part of this repository. The script reads a
directory that holds, per packing phi_0 = 0.XYZ, the files
  v_t_exp_XYZ.txt   time (s) <tab> surface velocity (mm/s)
  p_t_exp_XYZ.txt   time (s) <tab> basal excess pore pressure (Pa)
each with one header line (the layout of the digitised series that SedFoam
distributes in tutorials/Py/DATA/ExperimentalDataPailha2008).

For each phi_0 it finds the initial plastic fraction phi_pl,0 whose
lithostatic layer has the mean solid fraction phi_o = phi_0 (secant
iteration on runs of one short step; phi_o is read from the log), runs the
scene to the end time (default: the end of the longest measured series),
two runs at a time, with the settings of benchmarks/inclined_plane_avalanche/plot.py,
and plots model lines over the measured points; prints a table of both at
chosen times, and writes the computed series as a table (tab-separated,
next to the PNG, same name with _series.tsv). Runs are kept in the work directory and reused.

  benchmarks/inclined_plane_avalanche/compare_with_measurements.py [surface flags]
      MEASUREMENTS [build/dilatant] [png] [work directory] [end time (s)]

The surface flags are those of benchmarks/inclined_plane_avalanche/plot.py
(--help lists them); without one the runs read the surface as the scene
does. The figure, the series and the runs carry the flags' suffix in their
names.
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
from dilatant_tools.avalanche import AVALANCHE_STEPPING, describe_surface, series_times, surface_variant, write_series
from dilatant_tools.statistics import read_statistics
from dilatant_tools.variants import plastic_fraction_for, run_cached

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
surface_entries, suffix, surface_label, args = surface_variant(sys.argv[1:], __doc__)
if len(args) < 1:
    sys.exit(__doc__)
measurements = args[0]
exe = args[1] if len(args) > 1 else os.path.join(root, "build", "dilatant")
png = args[2] if len(args) > 2 else os.path.join(
    root, "doc", "validation", "inclined_plane_avalanche_measurements%s.png" % suffix)
work = args[3] if len(args) > 3 else os.path.join(
    root, "build", "inclined_plane_avalanche_measured%s_runs" % suffix)
scene = os.path.join(root, "prm", "verification", "inclined_plane_avalanche.prm")

packings = read_measurements(measurements)
end_time = float(args[4]) if len(args) > 4 else max(
    max(v[0][-1], p[0][-1]) for v, p in packings.values())
end_time = float("%.3g" % np.ceil(end_time))
os.makedirs(work, exist_ok=True)
plastic = {phi_0: plastic_fraction_for(exe, scene, os.path.join(work, "phi_o"), phi_0)
           for phi_0 in packings}


def run(phi_0):
    run_cached(exe, scene, os.path.join(work, "%g" % plastic[phi_0]), {
        "Initial state/Initial plastic solid fraction": "%g" % plastic[phi_0],
        "Time stepping/End time": "%g" % end_time,
        **AVALANCHE_STEPPING,
        "Field output/Time between field output": "%g" % end_time,
        **surface_entries}, end_time)


with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    list(pool.map(run, sorted(packings)))

fig, (ax_u, ax_p) = plt.subplots(1, 2, figsize=(12, 4.8))
times = [10, 50, 100, 200, 300, 500]
u_reach = 0.2  # mm/s: the end of the creep of the dense packings
print("| phi_0 | phi_pl,0 | phi_o | " + " | ".join(
    "u (mm/s) at %g s, measured / model" % t for t in times) +
    " | t (s) at u = %g mm/s, measured / model |" % u_reach)
print("|---|---|---|" + "---|" * (len(times) + 1))
rows_p = []
# The computed series at the packings of the measurements, as in
# benchmarks/inclined_plane_avalanche/plot.py: every 0.05 s up to 2 s, then
# every second (linear interpolation between the steps).
times_out = series_times(end_time)
series_header, series_columns = ["time (s)"], [times_out]
colors = plt.cm.viridis(np.linspace(0, 0.9, len(packings)))
for color, phi_0 in zip(colors, sorted(packings)):
    (tv, v), (tp, p) = packings[phi_0]
    out = os.path.join(work, "%g" % plastic[phi_0])
    log = open(out + ".log").read()
    phi_o = re.search(r"phi_o = ([0-9.eE+-]+)", log).group(1)
    cuts = log.count("repeating it with")
    s = read_statistics(os.path.join(out, "statistics"))
    t = s["Time (s)"]
    u = 1e3 * s["Solid velocity x at (0.000175, 0.0047) (m/s)"]
    pb = s["Pore pressure at (0.000175, 0) (Pa)"]
    series_header += ["u_s(4.7 mm) (m/s), phi_o = %s" % phi_o,
                      "basal p (Pa), phi_o = %s" % phi_o]
    series_columns += [np.interp(times_out, t, u / 1e3), np.interp(times_out, t, pb)]
    label = r"$\phi_0$ = %.3f" % phi_0
    ax_u.plot(tv, v, "o", ms=3.5, color=color)
    ax_u.plot(t, u, "-", lw=1.2, color=color, label=label)
    ax_p.plot(tp, p, "o", ms=3.5, color=color)
    ax_p.plot(t, pb, "-", lw=1.2, color=color, label=label)

    def pair(ts, vs, model_t, model_v, at):
        measured = "%.3g" % np.interp(at, ts, vs) if ts[0] <= at <= ts[-1] else "–"
        model = "%.3g" % np.interp(at, model_t, model_v) if at <= model_t[-1] else "–"
        return measured + " / " + model

    def reach(ts, vs):
        """The time from which on the velocity stays at or above u_reach
        (after the first steps' transient), linearly interpolated."""
        below = np.nonzero(vs < u_reach)[0]
        if len(below) == 0:
            return "%.0f" % ts[0]
        i = below[-1]
        if i == len(vs) - 1:
            return "not by %.0f s" % ts[-1]
        return "%.0f" % np.interp(u_reach, vs[i:i + 2], ts[i:i + 2])

    print("| %.3f | %g | %s | " % (phi_0, plastic[phi_0], phi_o) +
          " | ".join(pair(tv, v, t, u, at) for at in times) +
          " | %s / %s |" % (reach(tv, v), reach(t, u)))
    rows_p.append("| %.3f | %d | " % (phi_0, cuts) +
                  " | ".join(pair(tp, p, t, pb, at) for at in times) + " |")
print()
print("| phi_0 | step cuts | " + " | ".join(
    "basal p (Pa) at %g s, measured / model" % t for t in times) + " |")
print("|---|---|" + "---|" * len(times))
print("\n".join(rows_p))

ax_u.set_yscale("log")
ax_u.set_xlabel("time (s)")
ax_u.set_ylabel("surface velocity (mm/s)")
ax_u.set_xlim(0, end_time)
ax_u.legend(fontsize=8, loc="lower right")
ax_p.axhline(0, color="gray", lw=0.5)
ax_p.set_xlabel("time (s)")
ax_p.set_ylabel("basal excess pore pressure (Pa)")
ax_p.set_xlim(0, end_time)
fig.suptitle("Avalanche down 25$^\\circ$: measured (points, Pailha et al. 2008) and "
             "computed (lines; u_s at y = 4.7 mm, p at the bed)"
             + "\n" + surface_label)
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote " + png)
write_series(os.path.splitext(png)[0] + "_series.tsv",
             "Submerged avalanche (prm/verification/inclined_plane_avalanche.prm) at the initial packings of Pailha et al. (2008): solid velocity along the slope at y "
             "= 4.7 mm and basal excess pore pressure at (0.175 mm, 0), computed, written by benchmarks/inclined_plane_avalanche/compare_with_measurements.py"
             + "; surface: " + describe_surface(surface_entries, surface_label),
             series_header, series_columns)
