"""Read a statistics file of the executable: columns by their names."""
import numpy as np


def read_statistics(path):
    """Return {column name: numpy array} (numbers) or list (text columns)."""
    names, rows = [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                names.append(line.split(":", 1)[1].strip())
            elif line.strip():
                rows.append(line.split())
    columns = {}
    for i, name in enumerate(names):
        values = [row[i] for row in rows]
        try:
            columns[name] = np.array([float(v) for v in values])
        except ValueError:
            columns[name] = values
    return columns
