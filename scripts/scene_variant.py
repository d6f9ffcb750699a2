"""Write a parameter file that includes a scene and overrides some entries;
run it, or reuse a run that already reached its end time."""
import os
import re
import subprocess
import sys

from statistics_file import read_statistics
from dilatant_tools.parameters import read_entries  # noqa: F401 (used by the scripts)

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


def write_variant(path, scene, output_directory, entries):
    """Write to path: 'include scene', the output directory, and entries
    {"Subsection/Entry": value} (subsections may nest, "A/B/Entry")."""
    with open(path, "w") as f:
        f.write("include %s\n" % scene)
        f.write("set Output directory = %s\n" % output_directory)
        for name, value in entries.items():
            *sections, entry = name.split("/")
            for section in sections:
                f.write("subsection %s\n" % section)
            f.write("set %s = %s\n" % (entry, value))
            f.write("end\n" * len(sections))


def same_value(a, b):
    try:
        return float(a) == float(b)
    except ValueError:
        return a == b


def run_matches(output_directory, variant):
    """Whether the expanded parameters a run wrote (parameters.prm) hold
    every entry the variant file sets, with its value (the output directory
    aside, so that a run may be moved)."""
    expanded = os.path.join(output_directory, "parameters.prm")
    if not os.path.exists(expanded):
        return False
    written = read_entries(expanded)
    return all(name == "Output directory" or
               (name in written and same_value(written[name], value))
               for name, value in read_entries(variant).items())


def run_cached(exe, scene, output_directory, entries, end_time):
    """Run the scene with entries as output_directory + '.prm', its log in
    output_directory + '.log', unless a run there (statistics and log)
    already reached end_time with the same entries (those of the scene and
    of the variant, as its expanded parameters show; an entry neither sets
    is not compared, so a changed default is not seen). A run that stopped
    early, or with other entries, is run again from the start."""
    statistics = os.path.join(output_directory, "statistics")
    log_file = output_directory + ".log"
    variant = output_directory + ".prm"
    write_variant(variant, scene, output_directory, entries)
    if os.path.exists(statistics) and os.path.exists(log_file) and \
            run_matches(output_directory, variant):
        s = read_statistics(statistics)
        if len(s["Time (s)"]) and s["Time (s)"][-1] >= end_time * (1 - 1e-12):
            return
    with open(log_file, "w") as log:
        subprocess.run([exe, variant], check=True, stdout=log,
                       stderr=subprocess.STDOUT)


def mean_solid_fraction(exe, scene, work, phi_pl, entries=None):
    """phi_o of the scene's lithostatic layer settled at phi_pl (with
    entries), from the log of one short step in work (written before the
    step, whatever the step does)."""
    os.makedirs(work, exist_ok=True)
    out = os.path.join(work, "%.6f" % phi_pl)
    write_variant(out + ".prm", scene, out, {
        **(entries or {}),
        "Initial state/Initial plastic solid fraction": "%.6f" % phi_pl,
        "Time stepping/End time": 0.01,
        "Time stepping/Time step": 0.01})
    run = subprocess.run([exe, out + ".prm"], capture_output=True, text=True)
    found = re.search(r"phi_o = ([0-9.eE+-]+)", run.stdout)
    if found is None:
        sys.exit("%s.prm: no phi_o in the log (exit code %d):\n%s"
                 % (out, run.returncode, run.stdout + run.stderr))
    return float(found.group(1))


def plastic_fraction_for(exe, scene, work, phi_0, entries=None):
    """The phi_pl,0 (5 decimals) whose lithostatic layer has the mean solid
    fraction phi_o = phi_0: secant iteration (phi_o is smooth in phi_pl,0,
    slope 1/2 to 1)."""
    def misfit(phi_pl):
        return mean_solid_fraction(exe, scene, work, phi_pl, entries) - phi_0
    a, b = phi_0 - 0.04, phi_0 - 0.02
    fa, fb = misfit(a), misfit(b)
    for _ in range(8):
        if abs(fb) < 1e-6:
            break
        a, b, fa = b, b - fb * (b - a) / (fb - fa), fb
        fb = misfit(b)
    if abs(fb) >= 1e-5:
        sys.exit("no phi_pl,0 found for phi_0 = %g" % phi_0)
    return round(b, 5)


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
