# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of the Energy Geodesic proxy: every SurfaceModel x Method against the
exact great-circle distance, batches of id pairs, the trivial path and bad input."""

import numpy as np
from paraview.simple import *  # noqa: F401,F403

import surfelkit_testing as skt

skt.load_plugin(globals())

sphere = SurfelSphere(SubdivisionLevel=5)  # 4,098 surfels on the unit sphere
points = np.asarray(skt.fetch(sphere).GetPoints().GetData())
unit = points / np.linalg.norm(points, axis=1)[:, None]
n = len(unit)
assert n == 4098, n


def exact(a, b):
    return float(np.arccos(np.clip(unit[a] @ unit[b], -1.0, 1.0)))


# Two surfels about 90 degrees apart in generic directions. Not along an octahedron
# edge (e.g. from surfel 0): there the eSIG path is a chordal polyline of the great
# circle itself, shorter than the arc, and the geodesic rightly comes out longer than it.
a_dir = np.array([1.0, 2.0, 3.0]) / np.linalg.norm([1.0, 2.0, 3.0])
start = int(np.argmax(unit @ a_dir))
b_dir = np.cross(unit[start], [3.0, -1.0, 2.0])
b_dir /= np.linalg.norm(b_dir)
end = int(np.argmax(unit @ b_dir))
assert abs(exact(start, end) - np.pi / 2) < 0.05, exact(start, end)


def field(data, name, i=0):
    array = data.GetFieldData().GetArray(name)
    assert array is not None, "field array %r is missing" % name
    return array.GetValue(i)


def endpoints_match(line, a, b):
    """The first and last polyline points are the start and end surfel centres."""
    cell = line.GetCell(0)
    first = np.asarray(line.GetPoint(cell.GetPointId(0)))
    last = np.asarray(line.GetPoint(cell.GetPointId(cell.GetNumberOfPoints() - 1)))
    return np.allclose(first, points[a], atol=1e-6) and np.allclose(last, points[b], atol=1e-6)


# The MLS surface fits spheres locally (Core's MlsSurface test), so every model and
# method is held to 0.5 % of the unit sphere's geodesic.

for model in ("Surfels", "MLS"):
    for method in ("Energy", "Hofer-Pottmann"):
        geo = EnergyGeodesic(Input=sphere, StartId=start, EndId=end, SurfaceModel=model, Method=method)
        path = skt.fetch(geo, 0)
        initial = skt.fetch(geo, 1)
        length = field(path, "Length")
        initial_length = field(path, "InitialLength")
        g = exact(start, end)
        rel = abs(length - g) / g
        label = "%s/%s: length %.6f exact %.6f initial %.6f" % (model, method, length, g, initial_length)
        assert rel < 0.005, label
        assert length <= initial_length, label
        assert path.GetNumberOfLines() == 1 and initial.GetNumberOfLines() == 1, label
        assert endpoints_match(path, start, end) and endpoints_match(initial, start, end), label
        # The initial path on port 1 is the eSIG path the geodesic started from.
        assert abs(field(initial, "Length") - initial_length) < 1e-9, label
        assert path.GetCellData().GetArray("Length").GetValue(0) == length, label
        assert path.GetCellData().GetArray("Iterations").GetValue(0) > 0, label
        assert path.GetCellData().GetArray("LeftSurface").GetValue(0) == 0, label  # a sphere has no gaps
        print(label)

# MlsFit Plane: the weighted-average plane shrinks the unit sphere by about h^2 / 2, so
# Hofer-Pottmann's path on it comes out measurably shorter than on the sphere fit's surface.
hp = {fit: field(skt.fetch(EnergyGeodesic(Input=sphere, StartId=start, EndId=end, Method="Hofer-Pottmann",
                                          MlsFit=fit), 0), "Length") for fit in ("Sphere", "Plane")}
assert hp["Plane"] < hp["Sphere"] * (1 - 1e-3) and hp["Plane"] > 0.95 * exact(start, end), hp

# Noise handling: on a sphere whose surfels are shifted along their normals by up to a
# radius, the default (noise measured, disks averaged) comes out much closer to the
# great circle than the raw disks (NoiseThreshold -1), whose path climbs over the noise.
noisy = SurfelSphere(SubdivisionLevel=5, NoiseLevel=100, NormalJitter=10, Seed=3)
noisy_points = np.asarray(skt.fetch(noisy).GetPoints().GetData())
noisy_unit = noisy_points / np.linalg.norm(noisy_points, axis=1)[:, None]
g_noisy = float(np.arccos(np.clip(noisy_unit[start] @ noisy_unit[end], -1.0, 1.0)))
err = {t: abs(field(skt.fetch(EnergyGeodesic(Input=noisy, StartId=start, EndId=end, NoiseThreshold=t), 0), "Length")
              - g_noisy) / g_noisy for t in (0.15, -1.0)}
assert err[0.15] < 0.002 and err[0.15] < 0.5 * err[-1.0], err
# CurvedDisks: on a coarse sphere (258 surfels) flat tangent disks lie outside the sphere
# and the path on them comes out long; caps of the measured curvature remove that.
coarse = SurfelSphere(SubdivisionLevel=3)
coarse_unit = np.asarray(skt.fetch(coarse).GetPoints().GetData())
coarse_unit = coarse_unit / np.linalg.norm(coarse_unit, axis=1)[:, None]
g_coarse = float(np.arccos(np.clip(coarse_unit[10] @ coarse_unit[150], -1.0, 1.0)))
err = {c: abs(field(skt.fetch(EnergyGeodesic(Input=coarse, StartId=10, EndId=150, CurvedDisks=c), 0), "Length")
              - g_coarse) / g_coarse for c in (1, 0)}
assert err[1] < 0.001 and err[1] < 0.5 * err[0], err
# PenaltyRounds: at the thesis' Alpha alone (0 rounds) the path sinks below the disks and
# comes out short; the default 2 rounds put it on them.
lengths = {n: field(skt.fetch(EnergyGeodesic(Input=coarse, StartId=10, EndId=150, PenaltyRounds=n), 0), "Length")
           for n in (2, 0)}
assert lengths[0] < g_coarse and abs(lengths[2] - g_coarse) < 0.5 * abs(lengths[0] - g_coarse), (lengths, g_coarse)

# A batch: one polyline and one Length tuple per pair, in order; StartId/EndId ignored.
pairs = [(start, end), (10, 2000), (4097, 33)]
batch = EnergyGeodesic(Input=sphere, StartId=5, EndId=6, IdPairs=[i for p in pairs for i in p])
out = skt.fetch(batch, 0)
init = skt.fetch(batch, 1)
assert out.GetNumberOfLines() == 3 and init.GetNumberOfLines() == 3, (out.GetNumberOfLines(), init.GetNumberOfLines())
lengths = out.GetFieldData().GetArray("Length")
assert lengths.GetNumberOfTuples() == 3 and out.GetFieldData().GetArray("InitialLength").GetNumberOfTuples() == 3
for k, (a, b) in enumerate(pairs):
    assert abs(lengths.GetValue(k) - exact(a, b)) < 0.005 * exact(a, b), (k, lengths.GetValue(k), exact(a, b))
    assert out.GetCellData().GetArray("StartId").GetValue(k) == a
    assert out.GetCellData().GetArray("EndId").GetValue(k) == b
    # The batch runs on every core, with the same result as the pair alone.
    alone = field(skt.fetch(EnergyGeodesic(Input=sphere, StartId=a, EndId=b), 0), "Length")
    assert lengths.GetValue(k) == alone, (k, lengths.GetValue(k), alone)
# Clearing the batch brings StartId/EndId back.
batch.IdPairs = []
assert skt.fetch(batch, 0).GetNumberOfLines() == 1
assert abs(field(skt.fetch(batch, 0), "Length") - exact(5, 6)) < 0.005 * exact(5, 6)

# A Surfel Graph upstream gives the eSIG, as to Graph Geodesics: on a graph that keeps
# only neighbours within 6 degrees (1.69 against 1.59) the initial path is that graph's
# shortest path, not the default graph's.
sparse = SurfelGraph(Input=sphere, MaxNormalAngle=6.0, JoinSharpCreases=0)
on_sparse = field(skt.fetch(EnergyGeodesic(Input=sparse, StartId=start, EndId=end), 0), "InitialLength")
graph_path = field(skt.fetch(GraphGeodesics(Input=sparse, SourceIds=[start], TargetId=end), 1), "Length")
default_path = field(skt.fetch(EnergyGeodesic(Input=sphere, StartId=start, EndId=end), 0), "InitialLength")
assert abs(on_sparse - graph_path) < 1e-6 * graph_path, (on_sparse, graph_path)
assert abs(on_sparse - default_path) > 1e-4 * default_path, (on_sparse, default_path)
# Other line cells are no surfel graph: scan lines along the sphere's points are ignored.
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData  # noqa: E402

scanned = vtkPolyData()
scanned.ShallowCopy(skt.fetch(sphere))
scan = vtkCellArray()
scan.InsertNextCell(n)
for i in range(n):
    scan.InsertCellPoint(i)
scanned.SetLines(scan)
with_lines = TrivialProducer()
with_lines.GetClientSideObject().SetOutput(scanned)
on_lines = field(skt.fetch(EnergyGeodesic(Input=with_lines, StartId=start, EndId=end), 0), "InitialLength")
assert abs(on_lines - default_path) < 1e-9 * default_path, (on_lines, default_path)

# Identical start and end: the path is that one surfel, of length 0.
same = skt.fetch(EnergyGeodesic(Input=sphere, StartId=7, EndId=7), 0)
assert field(same, "Length") == 0.0 and field(same, "InitialLength") == 0.0

# Bad input: one clear error naming the problem.
text = skt.expect_error(lambda: EnergyGeodesic(Input=sphere, StartId=0, EndId=5000).UpdatePipeline())
assert "end id 5000 is out of range" in text, text
text = skt.expect_error(lambda: EnergyGeodesic(Input=sphere, StartId=-1, EndId=3).UpdatePipeline())
assert "start id -1 is out of range" in text, text
text = skt.expect_error(lambda: EnergyGeodesic(Input=sphere, IdPairs=[0, 1, 2, 9999]).UpdatePipeline())
assert "end id 9999 is out of range" in text, text
text = skt.expect_error(lambda: EnergyGeodesic(Input=sphere, IdPairs=[0, 1, 2]).UpdatePipeline())
assert "IdPairs holds 3 ids, an odd number" in text, text
# Weights the filter used to clamp silently now reach the solver's checks.
text = skt.expect_error(lambda: EnergyGeodesic(Input=sphere, StartId=0, EndId=3, Alpha=0, Beta=0).UpdatePipeline())
assert "Alpha and Beta are both 0" in text, text
text = skt.expect_error(lambda: EnergyGeodesic(Input=sphere, StartId=0, EndId=3, Alpha=-1).UpdatePipeline())
assert "Alpha and Beta must be finite non-negative numbers" in text, text
# A stiff penalty still runs, with a warning that says what it costs.
text = skt.messages(lambda: EnergyGeodesic(Input=sphere, StartId=0, EndId=3, Alpha=5000).UpdatePipeline())
assert "weights over 1000 hold the path" in text and "PenaltyRounds" in text, text
assert "hold the path" not in skt.messages(lambda: EnergyGeodesic(Input=sphere, StartId=0, EndId=3).UpdatePipeline())
# Disks too small to cover the surface (radii scaled apart from the points) are warned of.
def scaled_radii(factor):
    return Calculator(Input=sphere, ResultArrayName="Radius", Function="Radius*%g" % factor)


assert "radii are small" in skt.messages(
    lambda: EnergyGeodesic(Input=scaled_radii(0.3), StartId=start, EndId=end).UpdatePipeline())
assert "radii are small" not in skt.messages(
    lambda: EnergyGeodesic(Input=scaled_radii(0.7), StartId=start, EndId=end).UpdatePipeline())
# Through a Surfel Graph too, whose graph does not measure the radii itself.
assert "radii are small" in skt.messages(
    lambda: EnergyGeodesic(Input=SurfelGraph(Input=scaled_radii(0.3)), StartId=start, EndId=end).UpdatePipeline())
text = skt.expect_error(lambda: EnergyGeodesic(Input=sphere, StartId=0, EndId=3, SurfaceModel=1,
                                               MlsBandwidth=0).UpdatePipeline())
assert "bandwidth factor must be positive" in text, text
text = skt.expect_error(lambda: EnergyGeodesic(Input=sphere, StartId=0, EndId=3, SurfaceModel=2).UpdatePipeline())
assert "SurfaceModel must be 0 (Surfels) or 1 (MLS), got 2" in text, text

# Two disjoint sheets: no geodesic joins them.
two = AppendDatasets(Input=[SurfelPlane(), Transform(Input=SurfelPlane())])
two.Input[1].Transform.Translate = [5, 0, 0]
sheets = ExtractSurface(Input=two)
half = skt.fetch(sheets).GetNumberOfPoints() // 2
text = skt.expect_error(lambda: EnergyGeodesic(Input=sheets, StartId=0, EndId=half + 3).UpdatePipeline())
assert "different components" in text, text

# Points without normals or radii are not surfels.
no_normals = PassArrays(Input=sphere, PointDataArrays=["Radius"])
text = skt.expect_error(lambda: EnergyGeodesic(Input=no_normals, StartId=0, EndId=1).UpdatePipeline())
assert "normals" in text.lower(), text
no_radii = PassArrays(Input=sphere, PointDataArrays=["Normals"])
text = skt.expect_error(lambda: EnergyGeodesic(Input=no_radii, StartId=0, EndId=1).UpdatePipeline())
assert "radi" in text.lower(), text

print("ok")
