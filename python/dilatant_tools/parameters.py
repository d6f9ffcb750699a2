"""Read the entries of a parameter file (.prm) of the executable."""


def read_entries(path, into=None, sections=()):
    """The entries set in a parameter file, {"Subsection/Entry": value},
    following 'include' (relative to the working directory, as the
    executable reads it); later settings override earlier ones. A run's
    'parameters.prm' holds every entry."""
    into = {} if into is None else into
    sections = list(sections)
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line.startswith("include "):
                read_entries(line[len("include "):].strip(), into, sections)
            elif line.startswith("subsection "):
                sections.append(line[len("subsection "):].strip())
            elif line == "end":
                sections.pop()
            elif line.startswith("set "):
                name, value = line[len("set "):].split("=", 1)
                into["/".join(sections + [name.strip()])] = " ".join(value.split())
    return into


def read_points(value):
    """A list of points as the executable reads it, 'x, y; x, y': [(x, y)]."""
    return [tuple(float(c) for c in item.split(",")) for item in value.split(";") if item.strip()]
