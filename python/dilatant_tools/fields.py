"""Read the field output of the executable (.vtu, one file per rank): the
value of each field at the centre of every cell."""
import os
import re
import xml.etree.ElementTree as ElementTree

import meshio
import numpy as np


def read_arrays(path):
    """{name: array} of the point data of a .vtu file (Debian's
    python3-meshio); the vertices under 'points'."""
    mesh = meshio.read(path)
    arrays = dict(mesh.point_data)
    arrays["points"] = mesh.points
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


def outputs(run_directory):
    """[(time, path of the .pvtu record)] of every field output of a run,
    from its fields.pvd."""
    datasets = ElementTree.parse(run_directory + "/fields.pvd").getroot().iter("DataSet")
    return [(float(d.get("timestep")), os.path.join(run_directory, d.get("file")))
            for d in datasets]


def pieces(pvtu):
    """The .vtu files of one field output (one per rank), read by meshio."""
    folder = os.path.dirname(pvtu)
    return [meshio.read(os.path.join(folder, p))
            for p in re.findall(r'Source="([^"]+)"', open(pvtu).read())]


def output_at(run_directory, time):
    """The field output of a run nearest to time: (path of the rank-0 .vtu
    file, its time)."""
    t, pvtu = min(outputs(run_directory), key=lambda o: abs(o[0] - time))
    return pvtu[:-len(".pvtu")] + ".0.vtu", t


def weight_above_centres(phi, height, weight_per_phi):
    """Per row of cells of solid fraction phi and height height, bottom up:
    the buoyant weight (Pa) above the row's centre of the grains spread over
    their cells, half the row's own and all above; weight_per_phi =
    (rho_s - rho_f) g cos(theta)."""
    weight = weight_per_phi * height * np.asarray(phi)
    return weight / 2 + np.concatenate((np.cumsum(weight[::-1])[::-1][1:], [0.]))


def cell_centres(pvtu, name, points_per_cell=9):
    """x, y and the named field at the centre of every cell of one field
    output (all ranks' pieces; the middle point of each 3 x 3 patch, as
    cell_rows)."""
    meshes = pieces(pvtu)
    middle = points_per_cell // 2
    points = np.vstack([m.points[middle::points_per_cell] for m in meshes])
    values = np.concatenate([m.point_data[name][middle::points_per_cell] for m in meshes])
    return points[:, 0], points[:, 1], values


def front(x, y, phi, threshold, thickness):
    """The deposit front as the executable reports it (Deposit/Report front):
    the right edge of the last column of cells whose phi = threshold isoline
    (phi linear between cell centres, the upper crossing) lies higher than
    thickness; x, y, phi at the cell centres of a uniform mesh."""
    xs = np.unique(np.round(x, 10))
    dx = xs[1] - xs[0]
    result = 0.
    for xc in xs:
        column = np.abs(x - xc) < 1e-9
        order = np.argsort(y[column])
        heights, values = y[column][order], phi[column][order]
        above = np.nonzero(values >= threshold)[0]
        if len(above) == 0:
            continue
        k = above[-1]
        dy = heights[1] - heights[0]
        if k + 1 == len(values):
            height = heights[k] + dy / 2
        else:
            height = heights[k] + (values[k] - threshold) / (values[k] - values[k + 1]) * dy
        if height > thickness:
            result = max(result, xc + dx / 2)
    return result


def cell_boxes(pvtu, name, points_per_cell=9):
    """Every cell of one field output (all ranks' pieces) as (x0, y0, x1,
    y1) from its 3 x 3 patch, and the named field at its centre."""
    boxes, values = [], []
    for mesh in pieces(pvtu):
        patches = mesh.points[:, :2].reshape(-1, points_per_cell, 2)
        boxes.append(np.hstack((patches.min(axis=1), patches.max(axis=1))))
        values.append(mesh.point_data[name][points_per_cell // 2::points_per_cell])
    return np.vstack(boxes), np.concatenate(values)
