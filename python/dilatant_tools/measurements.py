"""Measured data shipped beside the repository (../shared/data, or the
directory DILATANT_DATA names)."""
import os

import numpy as np

DATA = os.environ.get("DILATANT_DATA") or os.path.normpath(
    os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data"))


def read_table(path):
    """A tab-separated table with one header line: {column: numpy array}."""
    with open(path) as f:
        names = f.readline().split()
    values = np.loadtxt(path, skiprows=1, ndmin=2)
    return {name: values[:, i] for i, name in enumerate(names)}
