#!/usr/bin/python3
"""Plot the flow solver's manufactured-solution errors against mesh size.

Reads the convergence tables that the tests check (tests/app/flow_mms_*.output,
written by `dilatant FILE.prm` with `set Program = flow convergence study`)
and writes doc/verification/flow_convergence.png.
"""
import glob
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.ticker
import numpy as np

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
files = sorted(f for f in glob.glob(os.path.join(root, "tests/app/flow_mms_*.output"))
               if "mpirun" not in f)
if not files:
    sys.exit("no tests/app/flow_mms_*.output found")

columns = ["u_s L2", "u_f L2", "p L2"]
fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), sharey=True)
for path in files:
    rows = []
    for line in open(path):
        parts = line.split()
        if len(parts) >= 8 and parts[0].isdigit():
            # cells DoFs then (error, rate) pairs; the first row has '-' rates
            numbers = [p for p in parts[2:] if p != "-"]
            errors = [float(v) for v in numbers if "e" in v]
            rows.append((int(parts[0]), errors))
    cells = np.array([r[0] for r in rows], dtype=float)
    h = 1.0 / np.sqrt(cells)
    label = os.path.basename(path)[len("flow_mms_"):-len(".output")].replace("_", " ")
    for k, name in enumerate(columns):
        # error columns: u_s L2, u_s H1, u_f L2, u_f H1, p L2, p H1
        e = np.array([r[1][2 * k] for r in rows])
        axes[k].loglog(h, e, "o-", label=label)
for k, (name, order) in enumerate(zip(columns, [3, 3, 2])):
    hh = np.array([1 / 4, 1 / 32])
    axes[k].loglog(hh, 0.5 * (hh / hh[0]) ** order * 3e-3 * (10 if order == 2 else 1),
                   "k--", lw=1, label="slope %d" % order)
    axes[k].set_title("relative " + name + " error")
    axes[k].set_xlabel("h (unit square)")
    axes[k].grid(True, which="both", alpha=0.3)
    axes[k].xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
axes[0].set_ylabel("|error| / |exact|")
axes[2].legend(fontsize=7)
fig.suptitle("Q2-Q2-Q1 two-phase flow, manufactured solution (phi in [1e-3, 0.6])")
fig.tight_layout()
out = os.path.join(root, "doc/verification/flow_convergence.png")
fig.savefig(out, dpi=110)
print("wrote", out)
