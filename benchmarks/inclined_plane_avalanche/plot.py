#!/usr/bin/python3
"""The submerged avalanche with dilatancy
(prm/verification/inclined_plane_avalanche.prm) for five initial packings
phi_o from 0.56 to 0.59: runs the scene for each initial plastic fraction
phi_pl,0 (the layer settled normal to the bed at that phi_pl) to the end
time, two runs at a time, and plots the surface velocity (solid velocity
probe at y = 4.7 mm), the basal excess pore pressure and the final velocity
profiles against the analytic steady mu(I_v) profile; prints a table and
writes the two time series of every packing as a table (tab-separated, next
to the PNG, same name with _series.tsv): every 0.05 s up to 2 s, then
every second (values at those times interpolated linearly between the
steps, which are 0.05 s apart except after a step cut).
Runs are kept in the work directory and reused when they reached the end
time with the same entries (dilatant_tools.variants.run_cached).
  benchmarks/inclined_plane_avalanche/plot.py [surface flags] [build/dilatant]
      [end time (s)] [png] [work directory]
"""
import concurrent.futures
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
from dilatant_tools.avalanche import AVALANCHE_STEPPING, SteadyFlow, describe_surface, series_times, surface_variant, write_series
from dilatant_tools.statistics import read_statistics
from dilatant_tools.variants import run_cached

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
surface_entries, suffix, surface_label, args = surface_variant(sys.argv[1:], __doc__)
exe = args[0] if len(args) > 0 else os.path.join(root, "build", "dilatant")
end_time = float(args[1]) if len(args) > 1 else 800
png = args[2] if len(args) > 2 else os.path.join(
    root, "doc", "verification", "inclined_plane_avalanche%s.png" % suffix)
work = args[3] if len(args) > 3 else os.path.join(
    root, "build", "inclined_plane_avalanche%s_runs" % suffix)
scene = os.path.join(root, "prm", "verification", "inclined_plane_avalanche.prm")
plastic_fractions = (0.519, 0.537, 0.556, 0.566, 0.575)


def run(phi_pl):
    run_cached(exe, scene, os.path.join(work, "%g" % phi_pl), {
        "Initial state/Initial plastic solid fraction": "%g" % phi_pl,
        "Time stepping/End time": "%g" % end_time,
        **AVALANCHE_STEPPING,
        "Field output/Time between field output": "%g" % end_time,
        **surface_entries}, end_time)


os.makedirs(work, exist_ok=True)
with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
    list(pool.map(run, plastic_fractions))

fig, (ax_u, ax_p, ax_y) = plt.subplots(1, 3, figsize=(15, 4.5))
times_out = series_times(end_time)
series_header, series_columns = ["time (s)"], [times_out]
flow = SteadyFlow(os.path.join(work, "%g" % plastic_fractions[0], "parameters.prm"))
print("I_v = %.4g, phi_inf = %.4f in steady flow" % (flow.viscous_number, flow.phi_inf))
print("| phi_pl,0 | phi_o | u_s(4.7 mm) at 1 s (m/s) | smallest basal p (Pa) | "
      "u_s(4.7 mm) at t_end (m/s) | basal p at t_end (Pa) | mean phi at t_end | "
      "steady u_surface (m/s) | steps | step cuts | top rows at t_end (phi) |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for phi_pl in plastic_fractions:
    out = os.path.join(work, "%g" % phi_pl)
    log = open(os.path.join(work, "%g.log" % phi_pl)).read()
    phi_o = [l for l in log.splitlines() if l.startswith("Lithostatic")][0].split(
        "phi_o = ")[1].split()[0]
    cuts = log.count("repeating it with")
    s = read_statistics(os.path.join(out, "statistics"))
    t = s["Time (s)"]
    u = s["Solid velocity x at (0.000175, 0.0047) (m/s)"]
    p = s["Pore pressure at (0.000175, 0) (Pa)"]
    rows = np.loadtxt(os.path.join(out, "solid_fraction_rows.txt"))
    y, phi_rows, u_rows = rows[:, 0], rows[:, 1], rows[:, 5]
    layer = phi_rows > 0.3
    solid_volume = np.sum(phi_rows * np.gradient(y)) * flow.width
    h, u_steady = flow.steady_layer(solid_volume)
    label = r"$\phi_o$ = %s" % phi_o
    line, = ax_u.plot(t, 1e3 * u, label=label)
    ax_p.plot(t, p, color=line.get_color(), label=label)
    ax_y.plot(1e3 * u_rows[layer], 1e3 * y[layer], "o", ms=3, color=line.get_color(),
              label=label + ", t = %g s" % t[-1])
    yy = np.linspace(0, h, 50)
    ax_y.plot(1e3 * u_steady * (1 - (1 - yy / h) ** 2), 1e3 * yy, "-", lw=0.8,
              color=line.get_color())
    series_header += ["u_s(4.7 mm) (m/s), phi_o = %s" % phi_o,
                      "basal p (Pa), phi_o = %s" % phi_o]
    series_columns += [np.interp(times_out, t, u), np.interp(times_out, t, p)]
    at_1s = np.interp(1.0, t, u)
    # The two highest rows holding grains (beyond the trace above a layer).
    top = np.where(phi_rows > 1e-2)[0][-2:]
    print("| %g | %s | %.3e | %.3f | %.3e | %.3f | %.4f | %.3e | %d | %d | %s |"
          % (phi_pl, phi_o, at_1s, p.min(), u[-1], p[-1], np.mean(phi_rows[layer]),
             u_steady, len(t) - 1, cuts,
             ", ".join("%.3f" % phi_rows[i] for i in top)))
ax_u.set_yscale("log")
ax_u.set_xlabel("time (s)")
ax_u.set_ylabel("surface velocity u_s at y = 4.7 mm (mm/s)")
ax_u.legend(fontsize=8)
ax_p.axhline(0, color="gray", lw=0.5)
ax_p.set_xlabel("time (s)")
ax_p.set_ylabel("basal excess pore pressure (Pa)")
ax_y.set_xlabel("u_s per row of cells at the end (mm/s)")
ax_y.set_ylabel("y (mm)")
ax_y.set_title(r"lines: steady $\mu(I_v)$ profile, $\phi = \phi_\infty$, p = 0", fontsize=9)
ax_y.legend(fontsize=7)
fig.suptitle(r"Avalanche down 25$^\circ$ with dilatancy ($\phi_c$ = 0.585), five initial packings"
             + "\n" + surface_label)
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote " + png)
write_series(os.path.splitext(png)[0] + "_series.tsv",
             "Submerged avalanche (prm/verification/inclined_plane_avalanche.prm): solid velocity along the slope at y = 4.7 mm "
             "and basal excess pore pressure at (0.175 mm, 0), written by benchmarks/inclined_plane_avalanche/plot.py"
             + "; surface: " + describe_surface(surface_entries, surface_label),
             series_header, series_columns)
