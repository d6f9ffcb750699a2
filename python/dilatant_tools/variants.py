"""Variants of a scene: a parameter file that includes the scene and
overrides some entries; run it, or reuse a run that already reached its end
time with the same entries."""
import os
import re
import subprocess
import sys

from dilatant_tools.parameters import read_entries
from dilatant_tools.statistics import read_statistics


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
