"""Write a parameter file that includes a scene and overrides some entries."""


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
