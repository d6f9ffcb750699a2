#!/usr/bin/python3
"""Compare runs of the Rondon columns with the measurements of Rondon,
Pouliquen & Aussillous (2011) (../shared/data/rondon2011): front position
and basal excess pore pressure against time, deposit profiles at the data's
times, and a table of the differences.

    benchmarks/rondon/compare_with_data.py DENSE_RUN LOOSE_RUN OUT_DIR

DENSE_RUN and LOOSE_RUN are 'Output directory' of prm/rondon_dense.prm
and prm/rondon_loose.prm runs ('-' to leave one out); the probes and the column come from
each run's parameters.prm. Writes OUT_DIR/rondon_front.png,
rondon_pressure.png, rondon_profiles.png and prints the table (Markdown).
Only times a run reached are compared."""
import glob
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from dilatant_tools import fields  # noqa: E402
from dilatant_tools.measurements import DATA, read_table  # noqa: E402
from dilatant_tools.parameters import read_entries, read_points  # noqa: E402
from dilatant_tools.statistics import read_csv  # noqa: E402

COLOURS = {"dense": "tab:blue", "loose": "tab:red"}
# The front of any grains, beside the deposit's ('Deposit/Solid fraction
# threshold' of the run): a column of cells counts where the phi = 0.1
# isoline lies higher than 'Deposit/Front thickness'. From the field outputs.
DILUTE_THRESHOLD = 0.1


def read_run(case, run):
    """The run's statistics, deposit profiles and probes; the data of the case."""
    entries = read_entries(run + "/parameters.prm")
    statistics = read_csv(run + "/statistics.csv")
    profiles_file = run + "/deposit_profiles.csv"
    profiles = read_csv(profiles_file) if os.path.exists(profiles_file) else None
    probes = read_points(entries["Probes/Pore pressure points"])
    folder = os.path.join(DATA, "rondon2011")
    data = {"front": read_table("%s/%s_front.tsv" % (folder, case)),
            "pressure": read_table("%s/%s_pressure.tsv" % (folder, case)),
            "profiles": {float(os.path.basename(p)[len(case) + len("_profile_t"):-len("s.tsv")]): read_table(p)
                         for p in glob.glob("%s/%s_profile_t*s.tsv" % (folder, case))}}
    thickness = float(entries["Deposit/Front thickness"])
    dilute = [(t, fields.front(*fields.cell_centres(f, "solid_fraction"), DILUTE_THRESHOLD,
                               thickness)) for t, f in fields.outputs(run)]
    return {"case": case, "entries": entries, "statistics": statistics,
            "profiles": profiles, "probes": probes, "data": data,
            "dilute_front": np.array(dilute)}


def probe_column(run, point):
    x, y = point
    for name in run["statistics"]:
        if name.startswith("Pore pressure at (") and np.allclose(
                [float(c) for c in name[len("Pore pressure at ("):name.index(")")].split(",")],
                [x, y]):
            return run["statistics"][name]
    raise KeyError("no pore pressure column of the probe (%g, %g)" % point)


def differences(run):
    """Rows of the table: the model at the data's times that the run reached."""
    s, data = run["statistics"], run["data"]
    t, end = s["Time (s)"], s["Time (s)"][-1]
    rows = []
    front = data["front"]
    threshold = run["entries"]["Deposit/Solid fraction threshold"]
    dilute = run["dilute_front"]
    for time, length in zip(front["time"], front["length"]):
        if time <= end:
            model = 100 * np.interp(time, t, s["Front position (m)"])
            rows.append((run["case"], "front at %.2f s (cm), phi %s" % (time, threshold),
                         length, model))
            if time <= dilute[-1, 0]:
                rows.append((run["case"], "front at %.2f s (cm), phi %g" % (time, DILUTE_THRESHOLD),
                             None, 100 * np.interp(time, dilute[:, 0], dilute[:, 1])))
    pressure = data["pressure"]
    reached = pressure["time"] <= end
    if reached.any():
        extremum = np.argmin if run["case"] == "dense" else np.argmax
        name = "minimum" if run["case"] == "dense" else "maximum"
        i = extremum(pressure["pressure"][reached])
        rows.append((run["case"], "pressure %s by %.2f s (Pa), data at %.2f s"
                     % (name, end, pressure["time"][reached][i]),
                     pressure["pressure"][reached][i], None))
        for point in run["probes"]:
            p = probe_column(run, point)
            j = extremum(p)
            rows.append((run["case"], "  model at x = %g cm (at %.2f s)" % (100 * point[0], t[j]),
                         None, p[j]))
    return rows


def end_time(runs):
    """The longest 'Time stepping/End time' of the runs (s)."""
    return max(float(r["entries"]["Time stepping/End time"]) for r in runs)


def save_time_series(fig, ax, runs, label, png):
    ax.set_xlabel("time after release (s)")
    ax.set_ylabel(label)
    ax.set_xlim(0, end_time(runs))
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=120)


def plot_front(runs, out):
    fig, ax = plt.subplots(figsize=(6, 4))
    for run in runs:
        c, s = COLOURS[run["case"]], run["statistics"]
        ax.plot(s["Time (s)"], 100 * s["Front position (m)"], color=c,
                label="%s, model, phi %s" % (run["case"], run["entries"]["Deposit/Solid fraction threshold"]))
        ax.plot(run["dilute_front"][:, 0], 100 * run["dilute_front"][:, 1], "--", color=c,
                label="%s, model, phi %g" % (run["case"], DILUTE_THRESHOLD))
        ax.plot(run["data"]["front"]["time"], run["data"]["front"]["length"], "o", color=c,
                mfc="none", label=run["case"] + ", Rondon et al. (2011)")
    save_time_series(fig, ax, runs, "front position (cm)", out + "/rondon_front.png")


def plot_pressure(runs, out):
    fig, ax = plt.subplots(figsize=(6, 4))
    for run in runs:
        c, s = COLOURS[run["case"]], run["statistics"]
        for point, style in zip(run["probes"], ["-", "--", ":"]):
            ax.plot(s["Time (s)"], probe_column(run, point), style, color=c,
                    label="%s, model at x = %g cm" % (run["case"], 100 * point[0]))
        ax.plot(run["data"]["pressure"]["time"], run["data"]["pressure"]["pressure"], "o",
                color=c, mfc="none", label=run["case"] + ", Rondon et al. (2011)")
    ax.axhline(0, color="0.6", lw=0.5)
    save_time_series(fig, ax, runs, "basal excess pore pressure (Pa)",
                     out + "/rondon_pressure.png")


def plot_profiles(runs, out):
    fig, axes = plt.subplots(len(runs), 1, figsize=(7, 2.8 * len(runs)), squeeze=False)
    for ax, run in zip(axes[:, 0], runs):
        profiles = run["profiles"]
        times = sorted(run["data"]["profiles"])
        colours = plt.cm.viridis(np.linspace(0, 0.9, max(len(times), 1)))
        taken = np.unique(profiles["Time (s)"]) if profiles is not None else []
        for time, colour in zip(times, colours):
            data = run["data"]["profiles"][time]
            ax.plot(100 * data["X"], 100 * data["Y"], "o", ms=3, mfc="none", color=colour,
                    label="data, %g s" % time)
            near = [t for t in taken if abs(t - time) < 0.05 * max(time, 1)]
            if near:
                rows = profiles["Time (s)"] == near[0]
                ax.plot(100 * profiles["x (m)"][rows], 100 * profiles["Deposit height (m)"][rows],
                        color=colour, label="model, %.2f s" % near[0])
        ax.set_title("%s column: deposit profiles (model: phi = %s isoline)"
                     % (run["case"], run["entries"]["Deposit/Solid fraction threshold"]),
                     fontsize=9)
        ax.set_xlabel("x (cm)")
        ax.set_ylabel("height (cm)")
        ax.set_xlim(0, 25)
        ax.set_ylim(0, 6)
        ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(out + "/rondon_profiles.png", dpi=120)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    runs = [read_run(case, run) for case, run in zip(("dense", "loose"), sys.argv[1:3])
            if run != "-"]
    out = sys.argv[3]
    plot_front(runs, out)
    plot_pressure(runs, out)
    plot_profiles(runs, out)
    print("| column | measure | data | model |\n|---|---|---|---|")
    for case, measure, data, model in sum((differences(r) for r in runs), []):
        print("| %s | %s | %s | %s |" % (case, measure, "" if data is None else "%.1f" % data,
                                        "" if model is None else "%.1f" % model))


if __name__ == "__main__":
    main()
