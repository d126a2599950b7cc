# SPDX-License-Identifier: BSD-3-Clause
"""SurfelKit quickstart: fast graph geodesics on a generated surfel sphere.

    pvpython --force-offscreen-rendering quickstart.py --plugin <build>/lib/paraview-plugins/SurfelKit/SurfelKit.so \
        [--level 6] [--output quickstart.png]

Prints the graph size, a graph path length against the exact great-circle distance, the
RMS error of the whole distance field and the energy-minimising geodesic's length, then
renders the field as splats with the graph path in red and the accurate one in yellow."""
import argparse
import math
import os
import sys
import time

from paraview.simple import *  # noqa: F401,F403 (the pvpython idiom)

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--plugin", required=True, help="path of SurfelKit.so")
parser.add_argument("--level", type=int, default=6, help="sphere subdivision level (6: 16,386 surfels)")
parser.add_argument("--output", default="quickstart.png", help="PNG picture to write")
args = parser.parse_args()

LoadPlugin(args.plugin, ns=globals())
from paraview import servermanager  # noqa: E402
from vtk.numpy_interface import dataset_adapter as dsa  # noqa: E402
import numpy as np  # noqa: E402

sphere = SurfelSphere(SubdivisionLevel=args.level)
graph = SurfelGraph(Input=sphere)
start = time.perf_counter()
graph.UpdatePipeline()
build_seconds = time.perf_counter() - start
graph_data = servermanager.Fetch(graph)
edges = graph_data.GetFieldData().GetArray("EdgeCount").GetValue(0)

surfels = dsa.WrapDataObject(servermanager.Fetch(sphere))
points = np.asarray(surfels.Points)
source = 0
# The target: the surfel nearest 120 degrees away, so the whole path faces the camera.
target = int(np.argmin(np.abs(points @ points[source] + 0.5)))

geodesics = GraphGeodesics(Input=graph, SourceIds=[source], TargetId=target)
start = time.perf_counter()
geodesics.UpdatePipeline()
geodesic_seconds = time.perf_counter() - start
field = dsa.WrapDataObject(servermanager.Fetch(geodesics, idx=0))
path = servermanager.Fetch(geodesics, idx=1)
length = path.GetFieldData().GetArray("Length").GetValue(0)

distance = np.asarray(field.PointData["GeodesicDistance"])
cosines = np.clip(points @ points[source], -1.0, 1.0)
exact = np.arccos(cosines)
mask = exact > 1e-9
rms = float(np.sqrt(np.mean(((distance[mask] - exact[mask]) / exact[mask]) ** 2)))
exact_length = float(exact[target])

print("surfels: %d, eSIG edges: %d (built in %.3f s)" % (len(points), edges, build_seconds))
print("graph path %d -> %d: %d surfels, length %.5f, exact geodesic %.5f (error %+.2f %%)"
      % (source, target, path.GetNumberOfPoints(), length, exact_length, 100 * (length - exact_length) / exact_length))
print("distance field: RMS relative error %.4f over %d surfels (computed in %.3f s with the path)"
      % (rms, int(mask.sum()), geodesic_seconds))

# The accurate geodesic between the same surfels: the graph path relaxed onto the disks.
accurate = EnergyGeodesic(Input=sphere, StartId=source, EndId=target)
start = time.perf_counter()
accurate.UpdatePipeline()
energy_seconds = time.perf_counter() - start
energy_length = servermanager.Fetch(accurate, idx=0).GetFieldData().GetArray("Length").GetValue(0)
print("energy-minimising path: length %.5f (error %+.4f %%, %.3f s including its setup)"
      % (energy_length, 100 * (energy_length - exact_length) / exact_length, energy_seconds))

view = CreateView("RenderView")
view.ViewSize = [900, 900]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
# SurfelKit outputs show as disks scaled by their Radius (Point Gaussian) by default.
splats = Show(OutputPort(geodesics, 0), view)
ColorBy(splats, ("POINTS", "GeodesicDistance"))
splats.LookupTable = GetColorTransferFunction("GeodesicDistance")
splats.LookupTable.ApplyPreset("Viridis (matplotlib)", True)
splats.LookupTable.RescaleTransferFunction(0.0, math.pi)
# Splats face the camera and stand up to a radius off the sphere: lift the paths above them.
lifted = Transform(Input=OutputPort(geodesics, 1))
lifted.Transform.Scale = [1.03, 1.03, 1.03]
tube = Tube(Input=lifted, Radius=0.01, NumberofSides=12)
line = Show(tube, view)
line.ColorArrayName = ["POINTS", ""]
line.AmbientColor = line.DiffuseColor = [0.85, 0.1, 0.1]
lifted_accurate = Transform(Input=OutputPort(accurate, 0))
lifted_accurate.Transform.Scale = [1.03, 1.03, 1.03]
accurate_line = Show(Tube(Input=lifted_accurate, Radius=0.01, NumberofSides=12), view)
accurate_line.ColorArrayName = ["POINTS", ""]
accurate_line.AmbientColor = accurate_line.DiffuseColor = [1.0, 0.85, 0.2]
# From above the paths' middle, tilted out of the great circle's plane so it shows as an arc.
middle = points[source] + points[target]
middle /= np.linalg.norm(middle)
across = np.cross(points[source], points[target])
across /= np.linalg.norm(across)
eye = middle + 0.6 * across
view.CameraPosition = list(4.0 * eye / np.linalg.norm(eye))
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = list(across)
Render(view)
SaveScreenshot(args.output, view, ImageResolution=[900, 900])
print("wrote", args.output)

# The example doubles as a test: the figures must be those of a working eSIG.
if not (rms < 0.05 and abs(length - exact_length) < 0.05 * exact_length and
        abs(energy_length - exact_length) < 0.1 * abs(length - exact_length) and os.path.getsize(args.output) > 10000):
    sys.exit("quickstart: the geodesic figures are off (see above)")
