#!/usr/bin/python3
"""Mesh convergence of a Rondon column: the measures of compare_with_data.py
(front at the data's times, the basal pressure extremum of each probe) for
runs of one column on several meshes, one column of the table per run.

    benchmarks/rondon/mesh_convergence.py CASE LABEL=RUN [LABEL=RUN ...]

CASE is dense or loose; each RUN is the 'Output directory' of a run of that
column, LABEL its name in the table (e.g. the cell size). Also each probe's
basal pressure at the data's times. A measure a run did not reach is left
empty. Prints the table (Markdown), with each run's
cells and flow DoFs at its end, steps and wall time."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
from compare_with_data import differences, probe_column, read_run  # noqa: E402


def pressures_at_data_times(run):
    """(measure, data, model) of each probe at the data's pressure times
    the run reached."""
    s, data = run["statistics"], run["data"]["pressure"]
    t = s["Time (s)"]
    rows = []
    for time, measured in zip(data["time"], data["pressure"]):
        if time <= t[-1]:
            for point in run["probes"]:
                rows.append(("basal p at %.2f s, x = %g cm (Pa)" % (time, 100 * point[0]),
                             measured, np.interp(time, t, probe_column(run, point))))
    return rows


def table_cell(value):
    """A model value, or (value, time) of an extremum; empty if not reached."""
    if value is None:
        return ""
    return "%.1f (%s)" % value if isinstance(value, tuple) else "%.1f" % value


def main():
    if len(sys.argv) < 3 or sys.argv[1] not in ("dense", "loose"):
        sys.exit(__doc__)
    case = sys.argv[1]
    labels, runs = zip(*(arg.split("=", 1) for arg in sys.argv[2:]))
    runs = [read_run(case, run) for run in runs]
    # The measures in the order of the longest run; the data from any run.
    table, data = {}, {}
    for label, run in zip(labels, runs):
        rows = [row[1:] for row in differences(run)] + pressures_at_data_times(run)
        for measure, measured, model in rows:
            # A probe's extremum: its time goes into the cell.
            if " (at " in measure:
                measure, _, when = measure.partition(" (at ")
                model = (model, when.rstrip(")"))
            table.setdefault(measure, {})[label] = model
            if measured is not None:
                data[measure] = measured
    print("| measure | data | " + " | ".join(labels) + " |")
    print("|---|---|" + "---|" * len(labels))
    for measure, values in table.items():
        cells = [table_cell(values.get(label)) for label in labels]
        print("| %s | %s | %s |" % (measure, "%.1f" % data[measure] if measure in data else "",
                                    " | ".join(cells)))
    rows = (("cells (end)", "Number of mesh cells", "%d"),
            ("flow DoFs (end)", "Number of flow degrees of freedom", "%d"))
    for name, column, form in rows:
        if all(column in r["statistics"] for r in runs):
            print("| %s | | %s |" % (name, " | ".join(form % r["statistics"][column][-1]
                                                        for r in runs)))
    print("| steps | | %s |" % " | ".join("%d" % len(r["statistics"]["Time (s)"]) for r in runs))
    wall = "Wall time since the start (s)"
    if all(wall in r["statistics"] for r in runs):
        print("| wall time (s) | | %s |" % " | ".join("%.0f" % r["statistics"][wall][-1]
                                                     for r in runs))


if __name__ == "__main__":
    main()
