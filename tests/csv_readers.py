#!/usr/bin/env python3
"""Every CSV under the folders given, read as users read them: pandas.read_csv(path) and
numpy.genfromtxt(path, names=True, delimiter=",") with no other option. Each must take the file's
first line as its column names and every other line as a row, and a column of numbers must come
out as numbers. Prints what it checked; exits 1 naming each file and what went wrong.

Usage: csv_readers.py MIN_FILES DIR [DIR ...]   (Debian: python3-pandas, python3-numpy)
"""
import math
import sys

import numpy
import pandas

from csv_files import header_and_rows, numeric_columns, report


def problems(path):
    header, body = header_and_rows(path)
    if not header:
        return ["empty"]
    numeric = numeric_columns(header, body)
    found = []
    if header[0].startswith("#"):
        found.append(f"the first line is a comment, not the header: {','.join(header)[:60]}")
    try:
        frame = pandas.read_csv(path)
        table = numpy.atleast_1d(numpy.genfromtxt(path, names=True, delimiter=","))
    except ValueError as e:
        return found + [f"not read: {str(e).splitlines()[0]}"]
    if list(frame.columns) != header:
        found.append(f"pandas read the columns {list(frame.columns)[:3]}..., not {header[:3]}...")
    if len(frame) != len(body):
        found.append(f"pandas read {len(frame)} rows, the file has {len(body)}")
    for name in numeric:
        if name in frame.columns and not pandas.api.types.is_numeric_dtype(frame[name]):
            found.append(f"pandas read the numbers of column {name} as {frame[name].dtype}")
    names = table.dtype.names or ()
    expected = tuple(numpy.lib._iotools.NameValidator()(header))
    if names != expected:
        found.append(f"numpy read the columns {names[:3]}..., not {expected[:3]}...")
    if table.shape[0] != len(body):
        found.append(f"numpy read {table.shape[0]} rows, the file has {len(body)}")
    for k, name in enumerate(names):
        if k < len(header) and header[k] in numeric:
            cells = [r[k] for r in body]
            read = [float(v) for v in table[name]]
            if any(not math.isclose(a, float(c), rel_tol=1e-12) and not (
                    math.isnan(a) and math.isnan(float(c))) for a, c in zip(read, cells)):
                found.append(f"numpy's column {name} differs from the file's numbers")
    return found


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    return report(sys.argv[2:], int(sys.argv[1]), problems, "pandas and numpy alike")


if __name__ == "__main__":
    sys.exit(main())
