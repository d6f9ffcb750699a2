#!/usr/bin/python3
"""A refinement study of a scene: runs it at a list of settings (mesh,
time steps, any entries) and writes one table (cells, flow DoFs, steps,
wall time, the relative L2 difference of every probe series against a
reference run and, where the scene reports them, of the deposit front and
of the deposit profiles), a figure of those differences against wall
time, and a figure of the probe series themselves.

    benchmarks/refinement_study/study.py SCENE OUT_DIR REFERENCE VARIANT...
        [--exe build/dilatant] [--end-time T] [--repeats N]

Each VARIANT is NAME or NAME:ENTRY=VALUE;ENTRY=VALUE..., entries written
"Subsection/Entry" as in the .prm; NAME alone runs the scene as it is.
REFERENCE names the variant the others are compared with (usually the
finest). Runs are kept in OUT_DIR/NAME and reused when they reached the end
time with the same entries (dilatant_tools.variants.run_cached); the table
goes to OUT_DIR/study.md and the figure to OUT_DIR/study.png. The probe
series are compared at the reference's output of every step, each run's
series interpolated linearly in time. The front ('Deposit/Report front')
is compared as a probe series; each deposit profile ('Deposit/Profile
times') as the relative L2 difference of the heights at the reference's
columns (the run's profile interpolated linearly in x), the largest over
the profile times. OUT_DIR/series.png draws every run's probe series
against time, one panel per probe. The wall time is the run's own
('Report wall time' is switched on); with --repeats N each variant runs N
times (OUT_DIR/NAME, NAME.2, ..., NAME.N; the same results, another wall
time) and the table gives the median wall time and the range. Runs go one
after another, in the current directory (run from the repository root
when the scene includes files relative to it). doc/studies/ holds the
studies made with it.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from dilatant_tools.parameters import read_entries  # noqa: E402
from dilatant_tools.statistics import read_csv  # noqa: E402
from dilatant_tools.variants import run_cached  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def parse_variant(text):
    """'NAME:A/B=1;C=2' -> (NAME, {"A/B": "1", "C": "2"})."""
    name, _, rest = text.partition(":")
    entries = {}
    for item in filter(None, (part.strip() for part in rest.split(";"))):
        key, _, value = item.partition("=")
        entries[key.strip()] = value.strip()
    return name, entries


def probe_columns(statistics):
    return [name for name in statistics if name.startswith(("Pore pressure at", "Solid velocity"))]


def relative_l2(t_ref, ref, t, values):
    """|run - reference| / |reference| over the reference's times."""
    inside = t_ref <= t[-1] * (1 + 1e-12)
    run = np.interp(t_ref[inside], t, values)
    norm = np.linalg.norm(ref[inside])
    return np.linalg.norm(run - ref[inside]) / norm if norm > 0 else np.nan


def front_difference(reference, run):
    """Relative L2 difference of the front series, as for the probes."""
    if "Front position (m)" not in reference or "Front position (m)" not in run:
        return np.nan
    return relative_l2(reference["Time (s)"], reference["Front position (m)"],
                       run["Time (s)"], run["Front position (m)"])


def profile_difference(reference_directory, directory):
    """Largest relative L2 difference of the deposit heights over the
    profile times both runs wrote (the run's heights interpolated at the
    reference's columns)."""
    files = [os.path.join(d, "deposit_profiles.csv") for d in (reference_directory, directory)]
    if not all(os.path.exists(f) for f in files):
        return np.nan
    reference, run = (read_csv(f) for f in files)
    largest = np.nan
    for time in np.unique(reference["Time (s)"]):
        ref = reference["Time (s)"] == time
        own = np.abs(run["Time (s)"] - time) < 1e-9 * max(1., time)
        if not own.any():
            continue
        heights = np.interp(reference["x (m)"][ref], run["x (m)"][own],
                            run["Deposit height (m)"][own])
        difference = (np.linalg.norm(heights - reference["Deposit height (m)"][ref])
                      / np.linalg.norm(reference["Deposit height (m)"][ref]))
        largest = difference if np.isnan(largest) else max(largest, difference)
    return largest


def plot_series(runs, names, probes, path):
    """Every run's probe series against time, one panel per probe."""
    fig, axes = plt.subplots(len(probes), 1, figsize=(6, 2.6 * len(probes)), sharex=True,
                             squeeze=False)
    for ax, probe in zip(axes[:, 0], probes):
        for name in names:
            ax.plot(runs[name]["Time (s)"], runs[name][probe], lw=1, label=name)
        ax.set_ylabel(probe.replace(" (Pa)", "\n(Pa)"), fontsize=8)
    axes[-1, 0].set_xlabel("t (s)")
    axes[0, 0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print("wrote " + path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("scene")
    parser.add_argument("out_dir")
    parser.add_argument("reference")
    parser.add_argument("variants", nargs="+")
    parser.add_argument("--exe", default=os.path.join(ROOT, "build", "dilatant"))
    parser.add_argument("--end-time", type=float)
    parser.add_argument("--repeats", type=int, default=1,
                        help="runs of each variant; the table has the median wall time")
    args = parser.parse_args()

    scene = os.path.abspath(args.scene)
    end_time = args.end_time or float(read_entries(scene)["Time stepping/End time"])
    variants = [parse_variant(v) for v in args.variants]
    names = [name for name, _ in variants]
    if args.reference not in names:
        sys.exit("the reference %s is not one of the variants %s" % (args.reference, names))
    os.makedirs(args.out_dir, exist_ok=True)

    runs, walls = {}, {}
    for name, entries in variants:
        walls[name] = []
        for repeat in range(1, args.repeats + 1):
            directory = os.path.abspath(os.path.join(
                args.out_dir, name if repeat == 1 else "%s.%d" % (name, repeat)))
            run_cached(args.exe, scene, directory,
                       {"Report wall time": "true", "Time stepping/End time": "%g" % end_time,
                        **entries},
                       end_time)
            statistics = read_csv(os.path.join(directory, "statistics.csv"))
            walls[name].append(statistics["Wall time since the start (s)"][-1])
            if repeat == 1:
                runs[name] = statistics

    reference = runs[args.reference]
    t_ref = reference["Time (s)"]
    probes = probe_columns(reference)
    measures = probes + ["front", "deposit profile"]
    rows = []
    for name in names:
        s = runs[name]
        errors = [relative_l2(t_ref, reference[p], s["Time (s)"], s[p]) for p in probes]
        errors += [front_difference(reference, s),
                   profile_difference(os.path.join(args.out_dir, args.reference),
                                      os.path.join(args.out_dir, name))]
        rows.append((name, int(s["Number of mesh cells"][-1]),
                     int(s["Number of flow degrees of freedom"][-1]), len(s["Time (s)"]) - 1,
                     float(np.median(walls[name])), errors))

    # Measures the scene does not report are left out.
    kept = [k for k in range(len(measures)) if not all(np.isnan(r[5][k]) for r in rows)]
    measures = [measures[k] for k in kept]
    rows = [r[:5] + ([r[5][k] for k in kept],) for r in rows]
    with open(os.path.join(args.out_dir, "study.md"), "w") as f:
        f.write("Scene `%s` to t = %g s; relative L2 difference of each probe series "
                "and of the front from `%s` (deposit profile: the largest relative L2 "
                "difference of the heights over the profile times).\n\n"
                % (os.path.relpath(scene, ROOT), end_time, args.reference))
        wall_heading = ("wall time (s)" if args.repeats == 1 else
                        "wall time (s): median of %d (range)" % args.repeats)
        f.write("| run | cells (end) | flow DoFs (end) | steps | %s | " % wall_heading
                + " | ".join(measures) + " |\n")
        f.write("|---|---|---|---|---|" + "---|" * len(measures) + "\n")
        for name, cells, dofs, steps, wall, errors in rows:
            differences = ["–" if name == args.reference else "%.2e" % e for e in errors]
            wall_text = "%.1f" % wall
            if args.repeats > 1:
                wall_text += " (%.1f–%.1f)" % (min(walls[name]), max(walls[name]))
            f.write("| %s | %d | %d | %d | %s | %s |\n" % (
                name, cells, dofs, steps, wall_text, " | ".join(differences)))
    print(open(os.path.join(args.out_dir, "study.md")).read())

    plot_series(runs, names, probes, os.path.join(args.out_dir, "series.png"))
    # A log axis needs positive differences: zeros (a front that did not
    # move) and a study of the reference alone leave nothing to draw.
    drawn = [(k, [(wall, errors[k], name) for name, _, _, _, wall, errors in rows
                  if name != args.reference and errors[k] > 0]) for k in range(len(measures))]
    drawn = [(k, points) for k, points in drawn if points]
    if not drawn:
        print("no differences to draw: study.png not written")
        return
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for k, points in drawn:
        probe = measures[k]
        ax.plot([p[0] for p in points], [p[1] for p in points], "o-", label=probe)
        for wall, error, name in points:
            ax.annotate(name, (wall, error), fontsize=7, xytext=(3, 3), textcoords="offset points")
    reference_wall = [wall for name, _, _, _, wall, _ in rows if name == args.reference][0]
    ax.axvline(reference_wall, color="k", ls="--", lw=0.8)
    ax.annotate(args.reference + " (reference)", (reference_wall, 0.5), xycoords=("data", "axes fraction"),
                rotation=90, fontsize=7, xytext=(-10, 0), textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel("relative L2 difference from %s" % args.reference)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out_dir, "study.png"), dpi=120)
    print("wrote " + os.path.join(args.out_dir, "study.png"))


if __name__ == "__main__":
    main()
