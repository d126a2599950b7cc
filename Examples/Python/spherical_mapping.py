# SPDX-License-Identifier: BSD-3-Clause
"""SurfelKit dense spherical mapping (thesis 3.2): the mapping error colour-coded on the
model and on the sphere, as in the thesis' figures 3.1 and 3.2.

    pvpython --force-offscreen-rendering spherical_mapping.py --plugin <build>/lib/paraview-plugins/SurfelKit/SurfelKit.so \
        [--mesh bunny00.off [--bijective]] [--references 100] [--method Dense] [--output spherical_mapping.png]

Without --mesh the model is a generated 3:2:1 ellipsoid of 4,098 surfels (a sphere
scaled by a Transform), so the example runs in seconds. With --mesh, a closed genus-0 OFF
mesh (e.g. libcgal-demo's data/meshes/bunny00.off) is read and mapped as it is: Spherical
Mapping puts surfels at its vertices from its faces, checks that it is closed and of
genus 0, and with --bijective makes a fold-free map. Prints the RMS mapping error, the folded fraction and
the time, then renders the model (left, seen from two sides) and its image on the unit
sphere (right), coloured by MappingError on the thesis' scale 0 .. 0.25."""
import argparse
import os
import sys
import time

from paraview.simple import *  # noqa: F401,F403 (the pvpython idiom)

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("--plugin", required=True, help="path of SurfelKit.so")
parser.add_argument("--mesh", help="closed genus-0 OFF mesh (default: a generated ellipsoid)")
parser.add_argument("--bijective", action="store_true", help="Bijective mode (meshes only)")
parser.add_argument("--references", type=int, default=100, help="ReferenceCount n")
parser.add_argument("--method", default="Dense", choices=["Dense", "Square Interpolated"])
parser.add_argument("--output", default="spherical_mapping.png", help="PNG picture to write")
args = parser.parse_args()

LoadPlugin(args.plugin, ns=globals())
from paraview import servermanager  # noqa: E402
import numpy as np  # noqa: E402

if args.mesh:
    model = OFFReader(FileName=args.mesh)
else:
    model = Transform(Input=SurfelSphere(SubdivisionLevel=5))
    model.Transform.Scale = [1.5, 1.0, 0.5]

mapping = SphericalMapping(Input=model, ReferenceCount=args.references, Method=args.method,
                           Bijective=int(args.bijective))
start = time.perf_counter()
mapping.UpdatePipeline()
seconds = time.perf_counter() - start
result = servermanager.Fetch(mapping, idx=0)
if result is None or result.GetFieldData().GetArray("RMSMappingError") is None:
    sys.exit("spherical_mapping: the mapping failed (see the error above)")
rms = result.GetFieldData().GetArray("RMSMappingError").GetValue(0)
folded = result.GetFieldData().GetArray("FoldedFraction").GetValue(0)
print("%s, n = %d: %d surfels, RMS mapping error %.4f, folded %.3f %%, %.2f s"
      % (args.method, args.references, result.GetNumberOfPoints(), rms, 100 * folded, seconds))

bounds = result.GetBounds()
size = max(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4])
centre = [0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5])]

view = CreateView("RenderView")
view.ViewSize = [1500, 600]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
lut = GetColorTransferFunction("MappingError")
lut.ApplyPreset("Jet", True)
lut.AutomaticRescaleRangeMode = "Never"


def show(proxy, port, translate, rotate=(0, 0, 0), scale=1.0):
    """Shows one output, moved into its place in the picture, coloured by the error."""
    placed = Transform(Input=OutputPort(proxy, port))
    placed.Transform.Translate = translate
    placed.Transform.Rotate = list(rotate)
    placed.Transform.Scale = [scale] * 3
    display = Show(placed, view)
    # Round points of a few pixels, larger for sparser models. (A Transform carries no
    # splat hint, and Point Gaussian splats here left a hole where they face the camera.)
    display.SetRepresentationType("Points")
    display.PointSize = max(2.0, min(8.0, 500.0 / np.sqrt(result.GetNumberOfPoints())))
    display.RenderPointsAsSpheres = 1
    display.Ambient, display.Diffuse, display.Specular = 1.0, 0.0, 0.0  # flat colours
    ColorBy(display, ("POINTS", "MappingError"))
    display.LookupTable = lut
    return display


# The model from the front and from behind, both centred and scaled to height 2, then the
# sphere.
unit = 2.0 / size
front = Transform(Input=mapping)
front.Transform.Translate = [-c for c in centre]
back = Transform(Input=mapping)
back.Transform.Translate = [-c for c in centre]
show(front, 0, [-4.6, 0, 0], scale=unit)
show(back, 0, [-1.8, 0, 0], rotate=(0, 180, 0), scale=unit)
show(mapping, 1, [1.8, 0, 0])
show(mapping, 1, [4.6, 0, 0], rotate=(0, 180, 0))
lut.RescaleTransferFunction(0.0, 0.25)
bar = GetScalarBar(lut, view)
bar.Title = "MappingError"
bar.ComponentTitle = ""
bar.TitleColor = bar.LabelColor = [0, 0, 0]
bar.Visibility = 1
Render(view)  # the first render resets the camera: place it afterwards
view.CameraPosition = [0, 0, 14]
view.CameraFocalPoint = [0, 0, 0]
view.CameraViewUp = [0, 1, 0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 2.6
Render(view)
SaveScreenshot(args.output, view, ImageResolution=[1500, 600])
print("wrote", args.output)

# The example doubles as a test: the default ellipsoid maps without folds and with the
# error a 3:2:1 ellipsoid allows (about 0.14 against the unit sphere).
if not args.mesh and not (0.05 < rms < 0.2 and folded < 0.01 and os.path.getsize(args.output) > 10000):
    sys.exit("spherical_mapping: the mapping figures are off (see above)")
