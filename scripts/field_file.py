"""Read the field output of the executable (deal.II's zlib-compressed
binary .vtu, one file per rank): the value of each field at the centre of
every cell."""
import base64
import re
import struct
import zlib

import numpy as np

_types = {"Float32": "<f4", "Float64": "<f8", "Int32": "<i4", "UInt8": "u1"}


def _decode(text, dtype):
    # A header of uint32 (blocks, block size, last block size, compressed
    # size of each block), base64 on its own, then the blocks, base64.
    text = text.strip()
    blocks = struct.unpack("<I", base64.b64decode(text[:8])[:4])[0]
    header_length = 4 * ((4 * (3 + blocks) + 2) // 3)
    header = struct.unpack("<%dI" % (3 + blocks),
                           base64.b64decode(text[:header_length]))
    data = base64.b64decode(text[header_length:])
    out, position = b"", 0
    for size in header[3:]:
        out += zlib.decompress(data[position:position + size])
        position += size
    return np.frombuffer(out, dtype=dtype)


def read_arrays(path):
    """{name: array} of a .vtu file; the vertices under 'points'."""
    xml = open(path).read()
    arrays = {}
    for m in re.finditer(r'<DataArray type="(\w+)"(?: Name="(\w+)")?'
                         r'(?: NumberOfComponents="(\d+)")? format="binary">\s*(.*?)\s*</DataArray>',
                         xml, re.S):
        kind, name, components, body = m.groups()
        values = _decode(body, _types[kind])
        if components:
            values = values.reshape(-1, int(components))
        arrays[name or "points"] = values
    return arrays


def cell_rows(path, names, points_per_cell=9):
    """Per row of cells (cells with the same centre height, averaged): the
    centre height and the named fields at the cell centres (the first
    component of a vector field, or the component given as 'name:1').
    The output writes each cell as one patch of 3 x 3 points (Q2); its
    middle point is the centre."""
    arrays = read_arrays(path)
    middle = points_per_cell // 2
    y = np.round(arrays["points"][middle::points_per_cell, 1], 10)
    heights = np.unique(y)
    rows = [heights]
    for name in names:
        field, _, component = name.partition(":")
        values = arrays[field]
        if values.ndim > 1:
            values = values[:, int(component or 0)]
        values = values[middle::points_per_cell]
        rows.append(np.array([values[y == h].mean() for h in heights]))
    return np.array(rows).T


def output_at(run_directory, time):
    """The field output of a run nearest to time, from its fields.pvd:
    (path of the rank-0 .vtu file, its time)."""
    pvd = open(run_directory + "/fields.pvd").read()
    outputs = [(float(t), f) for t, f in re.findall(
        r'<DataSet timestep="([^"]+)"[^>]* file="([^"]+)\.pvtu"', pvd)]
    t, name = min(outputs, key=lambda o: abs(o[0] - time))
    return "%s/%s.0.vtu" % (run_directory, name), t


def weight_above_centres(phi, height, weight_per_phi):
    """Per row of cells of solid fraction phi and height height, bottom up:
    the buoyant weight (Pa) above the row's centre of the grains spread over
    their cells, half the row's own and all above; weight_per_phi =
    (rho_s - rho_f) g cos(theta)."""
    weight = weight_per_phi * height * np.asarray(phi)
    return weight / 2 + np.concatenate((np.cumsum(weight[::-1])[::-1][1:], [0.]))
