"""ParaView's CSV reader, with its default options, reads every CSV under the folders given: the
file's first line as its column names, every other line as a row, a column of numbers as numbers.
Usage: pvpython paraview_csv_check.py MIN_FILES DIR [DIR ...]"""
import os
import sys

from paraview import servermanager
from paraview.simple import CSVReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from csv_files import header_and_rows, numeric_columns, report  # noqa: E402


def problems(path):
    header, body = header_and_rows(path)
    numeric = numeric_columns(header, body)
    table = servermanager.Fetch(CSVReader(FileName=[str(path)]))
    names = [table.GetColumnName(k) for k in range(table.GetNumberOfColumns())]
    found = []
    if names != header:
        found.append(f"columns {names[:3]}..., not {header[:3]}...")
    if table.GetNumberOfRows() != len(body):
        found.append(f"{table.GetNumberOfRows()} rows, the file has {len(body)}")
    for name in numeric:
        column = table.GetColumnByName(name)
        if column is not None and column.GetClassName() == "vtkStringArray":
            found.append(f"the numbers of column {name} read as text")
    return found


sys.exit(report(sys.argv[2:], int(sys.argv[1]), problems, "ParaView's CSV reader"))
