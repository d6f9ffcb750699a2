"""Read the statistics of a run: columns by their names (with units)."""
import csv

import numpy as np


def _columns(names, rows):
    columns = {}
    for i, name in enumerate(names):
        values = [row[i] if i < len(row) else "" for row in rows]
        try:
            columns[name] = np.array([float(v) for v in values])
        except ValueError:
            columns[name] = values
    return columns


def read_statistics(path):
    """The 'statistics' table (numbered column legend, ASPECT style):
    {column name: numpy array} (numbers) or list (text columns)."""
    names, rows = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                names.append(line.split(":", 1)[1].strip())
            elif line.strip():
                rows.append(line.split())
    return _columns(names, rows)


def read_csv(path):
    """A CSV file of the executable ('statistics.csv', 'deposit_profiles.csv'):
    {column name: numpy array} (numbers) or list (text columns)."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        names = next(reader)
        rows = list(reader)
    return _columns(names, rows)
