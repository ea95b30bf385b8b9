"""Readers of the LAMMPS output files the examples' plot scripts draw from: fix ave/time and
fix ave/histo files and the last snapshot of a text dump. Plain Python (no numpy), so that
every script can use them; import with

    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir,
                                    "tools"))
    from lammps_output import read_ave_time
"""


def read_ave_time(path):
    """fix ave/time file (header line "# TimeStep ...", one row per output): a dict column name
    -> list of values. Exits with a message if the file holds no data."""
    columns, rows = None, []
    with open(path) as handle:
        for line in handle:
            if line.startswith("# TimeStep"):
                columns = line[2:].split()
            elif line.strip() and not line.startswith("#"):
                rows.append([float(word) for word in line.split()])
    if columns is None or not rows:
        raise SystemExit("no data in %s" % path)
    return {name: [row[i] for row in rows] for i, name in enumerate(columns)}


def read_ave_histo(path):
    """fix ave/histo file: list of (step, bin coordinates, normalised counts)."""
    blocks = []
    with open(path) as handle:
        lines = [line.split() for line in handle if line.strip() and not line.startswith("#")]
    i = 0
    while i < len(lines):
        step, nbins = int(lines[i][0]), int(lines[i][1])
        rows = lines[i + 1:i + 1 + nbins]
        blocks.append((step, [float(r[1]) for r in rows], [float(r[3]) for r in rows]))
        i += 1 + nbins
    return blocks


def read_last_dump(path):
    """The last snapshot of a text dump (dump custom, write_dump): its column names and its
    rows as lists of floats."""
    with open(path) as handle:
        lines = handle.read().splitlines()
    start = max(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    names = lines[start - 1].split()[2:]
    rows = [[float(word) for word in line.split()] for line in lines[start:]]
    return names, rows
