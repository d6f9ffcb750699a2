"""The inclined-plane avalanche (prm/verification/inclined_plane_avalanche.prm,
inclined_plane_steady.prm): its analytic steady flow, read from a run's
parameters; the readings of the packing surface its drivers compare; its
stepping; the times and file of its series."""
import math
import sys

import numpy as np

from dilatant_tools.parameters import read_entries


class SteadyFlow:
    """The analytic steady flow of a run (its parameters.prm):
    mu(I_v) = mu_s + dmu / (1 + I_0 / I_v) = tan(theta) gives I_v; the
    packing is phi_inf(I_v) = phi_c / (1 + sqrt(I_v)), the pore pressure 0,
    and the velocity the half-parabola u(y) = u_surface (1 - (1 - y/h)^2)
    with u_surface = I_v (rho_s - rho_f) g cos(theta) phi h^2 / (2 rho_f nu_f)."""

    def __init__(self, parameters):
        e = read_entries(parameters)
        number = lambda name: float(e[name])  # noqa: E731
        mu_s = number("Granular rheology/Static friction coefficient")
        dmu = number("Granular rheology/Friction coefficient increment")
        i_0 = number("Granular rheology/Reference viscous number")
        phi_c = number("Granular rheology/Critical solid fraction")
        self.theta = math.radians(number("Materials/Slope angle"))
        self.rho_s = number("Materials/Solid density")
        self.rho_f = number("Materials/Fluid density")
        self.nu_f = number("Materials/Fluid kinematic viscosity")
        self.g = number("Materials/Gravitational acceleration")
        self.width = number("Geometry/Tank length")
        tan_theta = math.tan(self.theta)
        self.viscous_number = i_0 * (tan_theta - mu_s) / (mu_s + dmu - tan_theta)
        self.phi_inf = phi_c / (1 + math.sqrt(self.viscous_number))

    def surface_velocity(self, phi, h):
        """u_surface (m/s) of a layer of solid fraction phi and height h (m)."""
        return (self.viscous_number * (self.rho_s - self.rho_f) * self.g
                * math.cos(self.theta) * phi * h * h / (2 * self.rho_f * self.nu_f))

    def steady_layer(self, solid_volume):
        """(h, u_surface) of the steady layer holding solid_volume (m^2) over
        the tank's width: phi = phi_inf, h = solid_volume / (phi_inf width)."""
        h = solid_volume / self.width / self.phi_inf
        return h, self.surface_velocity(self.phi_inf, h)


# Readings of the surface of a packing (doc/model.md, "Surface cells",
# "Transport of phi"). The avalanche scene reads its surface cells as
# packed, moves phi with the sharp surface and caps the surface cell's p_ss
# by the cell weight; a variant that passes no surface entries runs that,
# SCENE_SURFACE names it for a script that compares it with another.
# PACKED_SURFACE: the same with the cap by the cell below (the scripts add
# the other caps to it); CELL_MEANS: the code's defaults, each cell read by
# its mean phi, upwind transport.
PACKED_SURFACE = {
    "Packing surface/Cell closures": "packed part",
    "Packing surface/Transport": "sharp surface",
    "Packing surface/Cell pressure cap": "cell below"}
SCENE_SURFACE = {
    **PACKED_SURFACE, "Packing surface/Cell pressure cap": "cell weight"}
CELL_MEANS = {
    "Packing surface/Cell closures": "cell mean",
    "Packing surface/Transport": "upwind",
    "Packing surface/Cell pressure cap": "cell below"}


# The stepping of the long avalanche runs: steps of up to 0.05 s; a failed
# Newton solve (25 iterations) is cut, up to 8 halvings, and the step grows
# back by 1.2 per step.
AVALANCHE_STEPPING = {
    "Two-phase flow/Maximum nonlinear iterations": 25,
    "Time stepping/Time step": 0.05,
    "Time stepping/Maximum step cuts": 8}



SURFACE_FLAGS_HELP = """Surface of the packing: without a flag the scene's own (surface cells
read as packed, sharp surface, p_ss capped by the cell weight);
--cell-means: the code's defaults (cell means, upwind transport), names
carry '_cell_means'; --packed-surface: packed and sharp, capped by the cell
below, names carry '_packed_surface'; with --linear-cap or
--cell-weight-cap as well, capped by the linear profile or the cell weight
(the latter is the scene's reading), names carry '_linear_cap' or
'_cell_weight_cap' after that."""


def surface_variant(argv, usage):
    """Read the surface flags of SURFACE_FLAGS_HELP from argv: returns the
    entries, the suffix of the names, a label for figures and series, and
    the other arguments. With --help: print usage and the flags, exit."""
    if "--help" in argv:
        print(usage.rstrip() + "\n" + SURFACE_FLAGS_HELP)
        sys.exit(0)
    caps = {"--linear-cap": "linear profile", "--cell-weight-cap": "cell weight"}
    flags = {"--cell-means", "--packed-surface", *caps}
    given = [a for a in argv if a in flags]
    rest = [a for a in argv if a not in flags]
    cap = [a for a in given if a in caps]
    packed = "--packed-surface" in given
    if "--cell-means" in given:
        if len(given) > 1:
            sys.exit("--cell-means stands alone")
        return dict(CELL_MEANS), "_cell_means", "cell means, upwind transport", rest
    if len(cap) > 1 or (cap and not packed):
        sys.exit("one of %s, with --packed-surface" % ", ".join(caps))
    if not packed:
        return {}, "", "surface cells packed, sharp surface, cell-weight cap", rest
    entries = dict(PACKED_SURFACE)
    if cap:
        entries["Packing surface/Cell pressure cap"] = caps[cap[0]]
    return (entries, "_packed_surface" + (cap[0][1:].replace("-", "_") if cap else ""),
            "surface cells packed, sharp surface, cap: %s"
            % entries["Packing surface/Cell pressure cap"], rest)


def describe_surface(entries, label):
    """The label of a surface variant with its entries, for the header of
    a series file."""
    if not entries:
        return label + " (the scene's)"
    return label + " (%s)" % ", ".join(
        "%s = %s" % (name.split("/")[-1], value) for name, value in entries.items())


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
