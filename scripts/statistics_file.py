"""Series of the avalanche study; the statistics reader of the package
python/dilatant_tools."""
import numpy as np

import dilatant_path  # noqa: F401
from dilatant_tools.statistics import read_statistics  # noqa: E402,F401 (used by the scripts)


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
