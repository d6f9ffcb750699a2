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


def series_times(end_time):
    """Output times of the avalanche series: every 0.05 s up to 2 s, then
    every second, up to end_time."""
    times = np.concatenate((np.arange(0, 2, 0.05), np.arange(2, end_time + 0.5, 1.0)))
    return times[times <= end_time * (1 + 1e-12)]


def write_series(path, comment, header, columns):
    """Write columns (equal-length sequences) tab-separated under a '# '
    comment line and a line of column names."""
    with open(path, "w") as f:
        f.write("# " + comment + "\n")
        f.write("\t".join(header) + "\n")
        for row in np.array(columns).T:
            f.write("\t".join("%.6g" % v for v in row) + "\n")
    print("wrote " + path)
