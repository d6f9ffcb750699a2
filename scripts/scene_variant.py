"""Write a parameter file that includes a scene and overrides some entries;
run it, or reuse a run that already reached its end time."""
import os
import re
import subprocess
import sys

from statistics_file import read_statistics

# The experimental reading of the surface of a packing: the surface cells
# read as packed and phi moved with the sharp surface (doc/model.md,
# "Surface cells", "Transport of phi").
PACKED_SURFACE = {
    "Two-phase flow/Surface cell closures": "packed part",
    "Two-phase flow/Surface transport": "sharp surface"}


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


def run_cached(exe, scene, output_directory, entries, end_time):
    """Run the scene with entries as output_directory + '.prm', its log in
    output_directory + '.log', unless a run there (statistics and log)
    already reached end_time."""
    statistics = os.path.join(output_directory, "statistics")
    log_file = output_directory + ".log"
    if os.path.exists(statistics) and os.path.exists(log_file):
        s = read_statistics(statistics)
        if len(s["Time (s)"]) and s["Time (s)"][-1] >= end_time * (1 - 1e-12):
            return
    write_variant(output_directory + ".prm", scene, output_directory, entries)
    with open(log_file, "w") as log:
        subprocess.run([exe, output_directory + ".prm"], check=True, stdout=log,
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
