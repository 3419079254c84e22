"""ParaView (pvpython) opens a run's particles.xmf: it has the expected time steps, and at the first
and the last the expected point count, every array of the frames with its components, finite
values and each particle id once.
Usage: pvpython paraview_check.py RUN_DIR FRAMES POINTS"""
import math
import sys

from paraview import servermanager
from paraview.simple import Xdmf3ReaderT

run, frames, points = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
components = {"velocity": 3, "pressure": 1, "density": 1, "phase": 1, "id": 1, "body": 1,
              "concentration": 1, "stress": 6}
reader = Xdmf3ReaderT(FileName=[run + "/particles.xmf"])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
failures = []
if len(times) != frames or times != sorted(times):
    failures.append(f"time steps {times}, expected {frames} increasing")
for t in (times[0], times[-1]):
    reader.UpdatePipeline(t)
    data = servermanager.Fetch(reader)
    if data.GetNumberOfPoints() != points:
        failures.append(f"t = {t}: {data.GetNumberOfPoints()} points, expected {points}")
    arrays = data.GetPointData()
    names = {arrays.GetArrayName(i) for i in range(arrays.GetNumberOfArrays())}
    if names != set(components):
        failures.append(f"t = {t}: arrays {sorted(names)}, expected {sorted(components)}")
    for name in names & set(components):
        a = arrays.GetArray(name)
        if a.GetNumberOfComponents() != components[name] or a.GetNumberOfTuples() != points:
            failures.append(f"t = {t}: {name} is {a.GetNumberOfTuples()} x "
                            f"{a.GetNumberOfComponents()}")
        elif not all(math.isfinite(a.GetComponent(i, c)) for i in range(points)
                     for c in range(components[name])):
            failures.append(f"t = {t}: {name} holds a value that is not finite")
    ids = arrays.GetArray("id")
    if ids is not None and len({int(ids.GetComponent(i, 0)) for i in range(points)}) != points:
        failures.append(f"t = {t}: particle ids are not unique")
for f in failures:
    print("paraview_check:", f)
print(f"paraview_check: {run}: {len(times)} time steps, {points} points, "
      f"{'FAILED' if failures else 'every array read'}")
sys.exit(1 if failures else 0)
