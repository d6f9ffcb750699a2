"""Measured data shipped beside the repository (../shared/data, or the
directory DILATANT_DATA names)."""
import glob
import os
import re
import sys

import numpy as np

DATA = os.environ.get("DILATANT_DATA") or os.path.normpath(
    os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data"))


def read_table(path):
    """A tab-separated table with one header line: {column: numpy array}."""
    with open(path) as f:
        names = f.readline().split()
    values = np.loadtxt(path, skiprows=1, ndmin=2)
    return {name: values[:, i] for i, name in enumerate(names)}


# The measured avalanche series of Pailha, Nicolas & Pouliquen (2008): a
# directory with, per initial packing phi_0 = 0.XYZ, the files
#   v_t_exp_XYZ.txt   time (s) <tab> surface velocity (mm/s)
#   p_t_exp_XYZ.txt   time (s) <tab> basal excess pore pressure (Pa)
# each with one header line (the layout of the digitised series that SedFoam
# distributes in tutorials/Py/DATA/ExperimentalDataPailha2008).


def read_series(path):
    """(times, values) of one file, sorted by time."""
    data = np.loadtxt(path, skiprows=1)
    order = np.argsort(data[:, 0])
    return data[order, 0], data[order, 1]


def read_measurements(directory):
    """{phi_0: ((t, u), (t, p))} of every packing in directory."""
    packings = {}
    for v_file in sorted(glob.glob(os.path.join(directory, "v_t_exp_*.txt"))):
        tag = re.search(r"v_t_exp_(\d+)\.txt$", v_file).group(1)
        p_file = os.path.join(directory, "p_t_exp_%s.txt" % tag)
        if not os.path.exists(p_file):
            sys.exit("%s: no pressure series next to %s" % (p_file, v_file))
        packings[float("0." + tag)] = (read_series(v_file), read_series(p_file))
    if not packings:
        sys.exit("%s: no files v_t_exp_*.txt" % directory)
    return packings
