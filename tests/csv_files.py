"""What tests/csv_readers.py and tests/paraview_csv_check.py share: the CSVs under some folders,
each one's header and rows as the file has them (Python's csv module), and the verdict on each."""
import csv
import pathlib


def csv_files(folders):
    """Every *.csv under the folders, sorted."""
    return sorted(p for d in folders for p in pathlib.Path(d).rglob("*.csv"))


def header_and_rows(path):
    """The first line's fields and the other lines' fields."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return (rows[0], rows[1:]) if rows else ([], [])


def numeric_columns(header, rows):
    """The names of the columns whose every cell is a number (NaN included)."""
    def is_number(cell):
        try:
            float(cell)
            return True
        except ValueError:
            return False
    return [name for k, name in enumerate(header)
            if rows and all(k < len(r) and is_number(r[k]) for r in rows)]


def report(folders, least, problems, reader):
    """Runs problems(path) (a list of what is wrong) on every CSV under the folders, prints each
    file's verdict, and returns the exit code: 1 when any has a problem or fewer than `least`
    were found, else 0."""
    files = csv_files(folders)
    bad = 0
    for path in files:
        found = problems(path)
        print(f"{'FAIL' if found else 'ok  '} {path}")
        for p in found:
            print(f"     {p}")
        bad += bool(found)
    if len(files) < least:
        print(f"found {len(files)} CSVs, expected at least {least}")
        return 1
    print(f"{len(files) - bad} of {len(files)} CSVs read by {reader}")
    return 1 if bad else 0
