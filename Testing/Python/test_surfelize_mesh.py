# SPDX-License-Identifier: BSD-3-Clause
"""SurfelizeMesh through the plugin: feature edges of ParaView's own sources, the surfel
set convention of the output, colours from point and cell data, the target count, strips
and a failing input.

Exits non-zero (an uncaught AssertionError) on any failure."""
import numpy as np
from paraview.simple import *  # noqa: F401,F403 (the proxies land in this namespace)
from vtk.numpy_interface import dataset_adapter as dsa

import surfelkit_testing as skt

skt.load_plugin(globals())


def field(dataset, name):
    return dataset.GetFieldData().GetArray(name).GetValue(0)


def expect(condition, what):
    if not condition:
        raise AssertionError(what)


def check_surfel_set(dataset, what):
    """The suite's convention: one vertex cell per point, Normals (active, unit), Radius > 0."""
    n = dataset.GetNumberOfPoints()
    expect(n > 0, "%s: no surfels" % what)
    expect(dataset.GetNumberOfVerts() == n and dataset.GetNumberOfPolys() == 0, "%s: not one vertex cell per point" % what)
    normals = dataset.GetPointData().GetNormals()
    expect(normals is not None and normals.GetName() == "Normals" and normals.GetDataType() == 10,
           "%s: no active float Normals" % what)
    lengths = np.linalg.norm(np.asarray(skt.point_array(dataset, "Normals")), axis=1)
    expect(np.all(np.abs(lengths - 1) < 1e-5), "%s: normals not unit" % what)
    radius = np.asarray(skt.point_array(dataset, "Radius"))
    expect(radius.dtype == np.float32 and np.all(radius > 0), "%s: Radius not positive float" % what)


# --- The unit cube (6 quads, 24 points: welded into 8): 12 creases, outward ----------
box = SurfelizeMesh(Input=Box(), LatticeSpacing=0.02)
cube = skt.fetch(box)
check_surfel_set(cube, "box")
expect(field(cube, "CreaseEdges") == 12, "box: %r crease edges, expected 12" % field(cube, "CreaseEdges"))
expect(field(cube, "BoundaryEdges") == 0 and field(cube, "NonManifoldEdges") == 0, "box: boundary edges found")
# The welded cube's topology (8 - 18 + 12 = 2), for Spherical Mapping's exact check.
expect(field(cube, "EulerCharacteristic") == 2 and field(cube, "MeshComponents") == 1, "box: not one sphere-like piece")
expect(field(cube, "SurfelCount") == cube.GetNumberOfPoints(), "box: SurfelCount is not the point count")
expect(cube.GetPointData().GetArray("RGB") is None, "box: RGB without colours in the input")
pts = np.asarray(dsa.WrapDataObject(cube).Points)
normals = np.asarray(skt.point_array(cube, "Normals"))
expect(np.all(np.sum(pts * normals, axis=1) > 0), "box: normals not outward")  # the Box is centred at 0
expect(np.all(np.abs(pts) <= 0.5 + 1e-6), "box: surfel centres off the cube")
# Spacing halves -> four times the lattice surfels, but the crease rows (spaced by
# 2 sqrt(2 r e_max), r ~ h / sqrt 2) only sqrt 2 times as many: 2.55 here.
finer = skt.fetch(SurfelizeMesh(Input=Box(), LatticeSpacing=0.01))
ratio = finer.GetNumberOfPoints() / cube.GetNumberOfPoints()
expect(2.3 < ratio < 3.0, "box: halving the spacing multiplied the count by %.2f" % ratio)
# A larger crease angle than 90 degrees: the cube has no crease left.
smooth = skt.fetch(SurfelizeMesh(Input=Box(), CreaseAngle=95, LatticeSpacing=0.05))
expect(field(smooth, "CreaseEdges") == 0, "box at 95 degrees: creases found")

# --- The same cube as triangle strips ------------------------------------------------
strips = skt.fetch(SurfelizeMesh(Input=TriangleStrips(Input=Triangulate(Input=Box())), LatticeSpacing=0.05))
expect(field(strips, "CreaseEdges") == 12, "strips: %r crease edges" % field(strips, "CreaseEdges"))

# --- A flat 4 x 4 plane: no crease, 16 boundary edges, one normal direction -----------
plane = skt.fetch(SurfelizeMesh(Input=Plane(XResolution=4, YResolution=4), LatticeSpacing=0.01))
check_surfel_set(plane, "plane")
expect(field(plane, "CreaseEdges") == 0, "plane: crease edges found")
expect(field(plane, "BoundaryEdges") == 16, "plane: %r boundary edges" % field(plane, "BoundaryEdges"))
nz = np.asarray(skt.point_array(plane, "Normals"))[:, 2]
expect(np.all(nz > 0.999999) or np.all(nz < -0.999999), "plane: normals not all +z or all -z")

# --- An open cylinder: two boundary loops of 32 edges ---------------------------------
tube = skt.fetch(SurfelizeMesh(Input=Cylinder(Resolution=32, Capping=0), LatticeSpacing=0.01))
expect(field(tube, "BoundaryEdges") == 64, "cylinder: %r boundary edges" % field(tube, "BoundaryEdges"))
expect(field(tube, "CreaseEdges") == 0, "cylinder: crease edges found")

# --- Point colours (floats 0..1 named RGB) are interpolated at each surfel ------------
sphere = Sphere(ThetaResolution=32, PhiResolution=32)
colored = Calculator(Input=sphere, ResultArrayName="RGB", Function="(coordsX+0.5)*iHat+0.25*jHat+0.5*kHat")
out = skt.fetch(SurfelizeMesh(Input=colored, LatticeSpacing=0.01))
rgb = out.GetPointData().GetArray("RGB")
expect(rgb is not None and rgb.GetDataType() == 3 and rgb.GetNumberOfComponents() == 3, "sphere: no uchar RGB")
rgb = np.asarray(skt.point_array(out, "RGB")).astype(float)
x = np.asarray(dsa.WrapDataObject(out).Points)[:, 0]
expect(np.all(rgb[:, 1] == 64) and np.all(rgb[:, 2] == 128), "sphere: constant channels changed")
expect(np.max(np.abs(rgb[:, 0] - (x + 0.5) * 255)) <= 1.01, "sphere: red not interpolated linearly")

# --- Cell colours: constant per face ---------------------------------------------------
faces = Calculator(Input=Box(), AttributeType="Cell Data", ResultArrayName="RGB", Function="0.5*iHat+0*jHat+1*kHat")
out = skt.fetch(SurfelizeMesh(Input=faces, LatticeSpacing=0.05))
rgb = np.asarray(skt.point_array(out, "RGB"))
expect(np.all(rgb == [128, 0, 255]), "box: cell colour not carried")

# --- Target count: within 10 % ----------------------------------------------------------
target = SurfelizeMesh(Input=Sphere(ThetaResolution=64, PhiResolution=64), SpacingMode="TargetCount", TargetCount=20000)
count = skt.fetch(target).GetNumberOfPoints()
expect(abs(count - 20000) <= 2000, "sphere: %d surfels for a target of 20000" % count)

expect(field(skt.fetch(target), "FeatureRelaxation") == 1, "sphere: e_max relaxed for a reachable target")

# A low target on a mesh of many creases (140 K surfels at the coarsest lattice):
# e_max and r_max are relaxed to meet it.
gear = SurfelizeMesh(Input=Cylinder(Resolution=64, Capping=1), CreaseAngle=5, SpacingMode="TargetCount", TargetCount=8000)
geared = skt.fetch(gear)
expect(abs(geared.GetNumberOfPoints() - 8000) <= 800, "faceted cylinder: %d surfels for 8000" % geared.GetNumberOfPoints())
expect(field(geared, "FeatureRelaxation") > 1 and field(geared, "OverEdgeErrorUsed") > 2e-4 * geared.GetLength(),
       "faceted cylinder: the feature budget was not relaxed")

# An unreachable target (fewer surfels than the cube's crease rows need) warns.
text = skt.messages(lambda: SurfelizeMesh(Input=Box(), SpacingMode="TargetCount", TargetCount=10).UpdatePipeline())
expect("TargetCount 10 not met" in text, "box: no warning for an unreachable target: %r" % text)

# --- One-component unsigned-char point scalars are a label, not a colour --------------
labels = skt.fetch(SurfelizeMesh(Input=Calculator(Input=Box(), ResultArrayName="label", ResultArrayType="Unsigned Char",
                                                  Function="7"), LatticeSpacing=0.05))
expect(labels.GetNumberOfPoints() > 0 and labels.GetPointData().GetArray("RGB") is None, "box: a label broke or coloured it")

# --- A point set is not a mesh: one clear error ---------------------------------------
text = skt.expect_error(lambda: SurfelizeMesh(Input=PointSource(NumberOfPoints=10)).UpdatePipeline())
expect("no faces" in text, "point input: %r" % text)
# The output of a failed run is empty: before, VTK's passed-on field data (SurfelCount,
# ...) of an upstream Surfelize Mesh looked like a result.
twice = SurfelizeMesh(Input=box)
text = skt.expect_error(lambda: twice.UpdatePipeline())
failed = skt.fetch(twice)
expect("no faces" in text and failed.GetNumberOfPoints() == 0 and failed.GetFieldData().GetNumberOfArrays() == 0,
       "surfels of surfels: %r, %d field arrays" % (text, failed.GetFieldData().GetNumberOfArrays()))

# --- Options out of range are refused by name, not clamped ------------------------------
text = skt.expect_error(lambda: SurfelizeMesh(Input=Box(), LatticeSpacing=0).UpdatePipeline())
expect("the lattice spacing h must be > 0" in text and "got 0" in text, "spacing 0: %r" % text)
text = skt.expect_error(lambda: SurfelizeMesh(Input=Box(), SpacingMode="TargetCount", TargetCount=-1).UpdatePipeline())
expect("TargetCount must be at least 1, got -1" in text, "count -1: %r" % text)
text = skt.expect_error(lambda: SurfelizeMesh(Input=Box(), CreaseAngle=-10).UpdatePipeline())
expect("the crease angle must be in [0, 180] degrees" in text, "crease -10: %r" % text)
text = skt.expect_error(lambda: SurfelizeMesh(Input=Box(), SpacingMode=7).UpdatePipeline())
expect("SpacingMode must be 0 (Spacing) or 1 (TargetCount), got 7" in text, "mode 7: %r" % text)

print("test_surfelize_mesh: all checks passed")
