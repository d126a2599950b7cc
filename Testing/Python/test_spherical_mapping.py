# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of the Spherical Mapping proxy: a sphere maps onto itself up to a
rotation, both outputs and their arrays, the baseline method, a fixed seed reproduces,
and inputs that are not one closed surface are refused with the reason (small holes and
handles of a point set get a warning)."""
import os
import tempfile

import numpy as np
from paraview.simple import *  # noqa: F401,F403

import surfelkit_testing as skt

skt.load_plugin(globals())

sphere = SurfelSphere(SubdivisionLevel=4)  # 1,026 surfels on the unit sphere
points = np.asarray(skt.fetch(sphere).GetPoints().GetData())
n = len(points)
assert n == 1026, n


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    assert array is not None, "field array %r is missing" % name
    return array.GetValue(0)


mapping = SphericalMapping(Input=sphere, ReferenceCount=30, Seed=2)
surfels = skt.fetch(mapping, 0)
on_sphere = skt.fetch(mapping, 1)
coords = np.asarray(skt.point_array(surfels, "SphereCoordinates"))
error = np.asarray(skt.point_array(surfels, "MappingError"))
assert coords.shape == (n, 3), coords.shape
assert np.allclose(np.linalg.norm(coords, axis=1), 1.0, atol=1e-5)
assert error.shape == (n,) and np.all(error >= 0)
rms = field(surfels, "RMSMappingError")
assert abs(rms - np.sqrt(np.mean(error.astype(float) ** 2))) < 1e-5, rms
# The eSIG's distances run about 1.5 % long; nothing else separates a sphere from its map.
assert rms < 0.02, rms
assert field(surfels, "FoldedFraction") == 0.0
assert abs(field(surfels, "DistanceScale") - np.pi) < 0.06 * np.pi  # twice the mean distance
assert surfels.GetFieldData().GetArray("ReferenceIds").GetNumberOfTuples() == 30
# Port 0 keeps the input geometry; port 1 puts the surfels on the unit sphere.
assert np.allclose(np.asarray(surfels.GetPoints().GetData()), points)
assert np.allclose(np.asarray(on_sphere.GetPoints().GetData()), coords)
assert np.allclose(np.asarray(skt.point_array(on_sphere, "Normals")), coords)
# A rotation (or mirror) of the input: the best orthogonal fit leaves little.
u, _, vt = np.linalg.svd(coords.T @ points)
rotated = points @ (u @ vt).T
assert np.max(np.linalg.norm(rotated - coords, axis=1)) < 0.03

# The same seed reproduces the mapping exactly.
again = np.asarray(skt.point_array(skt.fetch(SphericalMapping(Input=sphere, ReferenceCount=30, Seed=2), 0),
                                   "SphereCoordinates"))
assert np.array_equal(again, coords)
# The fold repair (FoldRepair, off by default) leaves a fold-free map as it is.
repaired = np.asarray(skt.point_array(skt.fetch(SphericalMapping(Input=sphere, ReferenceCount=30, Seed=2,
                                                                 FoldRepair=1), 0), "SphereCoordinates"))
assert np.array_equal(repaired, coords)

# Bijective (off by default) on a mesh: a triangulated sphere with a Radius array; no
# triangle of the map turns over.
mesh = Calculator(Input=Sphere(Radius=1.0, ThetaResolution=32, PhiResolution=17), ResultArrayName="Radius",
                  Function="0.25")
bijective = skt.fetch(SphericalMapping(Input=mesh, ReferenceCount=30, Seed=2, Bijective=1, BijectiveRounds=20), 0)
polys = bijective.GetPolys()
assert polys.GetNumberOfCells() > 0
tri = np.asarray(polys.GetConnectivityArray()).reshape(-1, 3)
mapped = np.asarray(skt.point_array(bijective, "SphereCoordinates")).astype(float)
a, b, c = mapped[tri[:, 0]], mapped[tri[:, 1]], mapped[tri[:, 2]]
turn = np.einsum("ij,ij->i", a, np.cross(b, c))
assert np.all(turn > 0) or np.all(turn < 0), (np.sum(turn > 0), np.sum(turn < 0))
assert field(bijective, "RMSMappingError") < 0.05, field(bijective, "RMSMappingError")
# No surfel of the fold-free mesh map is counted folded, and the coordinates are
# doubles, so that faces too small for float keep their turn.
assert field(bijective, "FoldedFraction") == 0.0
assert bijective.GetPointData().GetArray("SphereCoordinates").GetDataTypeAsString() == "double"
# A bare mesh (no Normals or Radius, as an OFF file reads) is mapped as it is: surfels at
# its vertices from its faces, which the output carries; the same fold-free map.
bare = PassArrays(Input=Sphere(Radius=1.0, ThetaResolution=32, PhiResolution=17), PointDataArrays=[])
bare_map = skt.fetch(SphericalMapping(Input=bare, ReferenceCount=30, Seed=2, Bijective=1, BijectiveRounds=20), 0)
assert skt.fetch(bare).GetPointData().GetArray("Normals") is None
assert bare_map.GetPointData().GetArray("Radius") is not None and bare_map.GetPointData().GetNormals() is not None
assert field(bare_map, "FoldedFraction") == 0.0
assert field(bare_map, "RMSMappingError") < 0.05, field(bare_map, "RMSMappingError")
# Dense on that mesh tries the mesh start; MeshStartRounds 0 turns it off, and a point
# set never has one. MeshStartKept says which result came out.
dense_mesh = SphericalMapping(Input=mesh, ReferenceCount=30, Seed=2)
assert field(skt.fetch(dense_mesh), "MeshStartKept") in (0.0, 1.0)
dense_mesh.MeshStartRounds = 0
assert field(skt.fetch(dense_mesh), "MeshStartKept") == 0.0
assert field(skt.fetch(SphericalMapping(Input=sphere, ReferenceCount=30)), "MeshStartKept") == 0.0
text = skt.expect_error(lambda: SphericalMapping(Input=mesh, MeshStartRounds=-1).UpdatePipeline())
assert "MeshStartRounds must not be negative" in text, text
# A point set has no triangles for it: refused, with the reason.
text = skt.expect_error(lambda: SphericalMapping(Input=sphere, ReferenceCount=30, Bijective=1).UpdatePipeline())
assert "Bijective needs a mesh" in text, text

# The Elad-Kimmel baseline on a sphere is as good.
square = skt.fetch(SphericalMapping(Input=sphere, Method="Square Interpolated", ReferenceCount=200), 0)
assert field(square, "RMSMappingError") < 0.03, field(square, "RMSMappingError")

# A 3:1:1 spheroid folds under the stress (Core's ElongatedSpheroidsFoldUnderTheStress):
# the Folded array marks exactly what FoldedFraction counts, and a warning says so; the
# sphere above warns of nothing.
spheroid = Transform(Input=SurfelSphere(SubdivisionLevel=4))
spheroid.Transform.Scale = [3.0, 1.0, 1.0]
long_map = SphericalMapping(Input=spheroid)
text = skt.messages(lambda: long_map.UpdatePipeline())
mapped = skt.fetch(long_map, 0)
marks = np.asarray(skt.point_array(mapped, "Folded"))
assert marks.shape == (1026,) and set(np.unique(marks)) <= {0, 1}
assert field(mapped, "FoldedFraction") > 0.3 and abs(marks.mean() - field(mapped, "FoldedFraction")) < 1e-9
assert "The map folds %.1f %% of the surfels" % (100 * marks.mean()) in text, text
assert "Bijective" in text, text
assert not np.asarray(skt.point_array(surfels, "Folded")).any()
text = skt.messages(lambda: SphericalMapping(Input=sphere, ReferenceCount=30, Seed=2).UpdatePipeline())
assert "folds" not in text and "handle" not in text, text
# Four references of a sphere lie on one great circle: half the map comes out mirrored,
# and the warning names the reference count, not elongated parts.
few = SphericalMapping(Input=sphere, ReferenceCount=4)
text = skt.messages(lambda: few.UpdatePipeline())
assert field(skt.fetch(few, 0), "FoldedFraction") > 0.3, field(skt.fetch(few, 0), "FoldedFraction")
assert "With 4 references" in text and "ReferenceCount 10 or more" in text and "elongated" not in text, text

# A torus point cloud (read as points, surfels estimated) has a handle: mapped, with a
# warning that says so.
with tempfile.TemporaryDirectory() as folder:
    u, v = np.meshgrid(np.linspace(0, 2 * np.pi, 120, endpoint=False), np.linspace(0, 2 * np.pi, 36, endpoint=False))
    ring = 1.0 + 0.35 * np.cos(v)
    xyz = np.column_stack([(ring * np.cos(u)).ravel(), (ring * np.sin(u)).ravel(), (0.35 * np.sin(v)).ravel()])
    cloud = os.path.join(folder, "torus.xyz")
    np.savetxt(cloud, xyz, fmt="%.7f")
    torus = EstimateSurfels(Input=PWNReader(FileName=cloud))
    text = skt.messages(lambda: SphericalMapping(Input=torus, ReferenceCount=20).UpdatePipeline())
assert "looks like a surface with a handle" in text, text

# Small holes (a sphere with 20 holes of 2 disk radii) leave boundary surfels in small
# groups only, which spike tips make too: mapped, with a warning that says so.
from vtkmodules.util.numpy_support import numpy_to_vtk  # noqa: E402
from vtkmodules.vtkCommonCore import vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: E402

fine = skt.fetch(SurfelSphere(SubdivisionLevel=6))
xyz = np.asarray(fine.GetPoints().GetData())
radius = np.asarray(fine.GetPointData().GetArray("Radius"))
centres = np.random.default_rng(1).normal(size=(20, 3))
centres /= np.linalg.norm(centres, axis=1)[:, None]
keep = np.all(np.linalg.norm(xyz[:, None, :] - centres[None], axis=2) >= 2 * radius.mean(), axis=1)
holed = vtkPolyData()
holed_points = vtkPoints()
holed_points.SetData(numpy_to_vtk(np.ascontiguousarray(xyz[keep]), deep=True))
holed.SetPoints(holed_points)
for name in ("Normals", "Radius"):
    values = np.asarray(fine.GetPointData().GetArray(name))[keep]
    array = numpy_to_vtk(np.ascontiguousarray(values), deep=True)
    array.SetName(name)
    holed.GetPointData().AddArray(array)
holed_source = TrivialProducer()
holed_source.GetClientSideObject().SetOutput(holed)
text = skt.messages(lambda: SphericalMapping(Input=holed_source, ReferenceCount=10).UpdatePipeline())
assert "so do small holes" in text and "ERROR" not in text, text

# Not one closed surface: refused, with the reason.
text = skt.expect_error(lambda: SphericalMapping(Input=SurfelPlane(), ReferenceCount=10).UpdatePipeline())
assert "the rim of a hole" in text, text
moved = Transform(Input=SurfelSphere(SubdivisionLevel=3))
moved.Transform.Translate = [5.0, 0.0, 0.0]
two = ExtractSurface(Input=AppendDatasets(Input=[SurfelSphere(SubdivisionLevel=3), moved]))
text = skt.expect_error(lambda: SphericalMapping(Input=two, ReferenceCount=10).UpdatePipeline())
assert "2 connected components" in text, text
# Surfelize Mesh's output is checked against its mesh (field data), not by the
# point-set tests: an open mesh is refused by its boundary edges ...
text = skt.expect_error(lambda: SphericalMapping(Input=SurfelizeMesh(Input=Plane(), LatticeSpacing=0.02),
                                                 ReferenceCount=10).UpdatePipeline())
assert "the mesh the surfels were made from is not a closed surface (4 boundary edges" in text, text
# ... and a closed one maps. Its normals estimated again keep the points, and with them
# the record. (A box passes the point-set tests as well; that the record replaces them
# is shown on cow.off, whose spikes those tests take for holes, in test_cgal_data.py,
# and on a prism in the unit tests.)
box = SurfelizeMesh(Input=Box(), LatticeSpacing=0.05)
assert field(skt.fetch(SphericalMapping(Input=box, ReferenceCount=10)), "RMSMappingError") < 0.05  # measured 0.043
reestimated = skt.fetch(EstimateSurfels(Input=box, NeighborCount=20))
assert field(reestimated, "EulerCharacteristic") == 2
assert field(reestimated, "SurfelCount") == reestimated.GetNumberOfPoints() == skt.fetch(box).GetNumberOfPoints()
# Parameters out of range are refused by name, not clamped (3 references gave a degenerate map).
text = skt.expect_error(lambda: SphericalMapping(Input=sphere, ReferenceCount=3).UpdatePipeline())
assert "ReferenceCount must be at least 4, got 3" in text, text
text = skt.expect_error(lambda: SphericalMapping(Input=sphere, ReferenceCount=30, Iterations=-1).UpdatePipeline())
assert "Iterations must not be negative, got -1" in text, text
text = skt.expect_error(lambda: SphericalMapping(Input=sphere, ReferenceCount=30, Method=7).UpdatePipeline())
assert "Method must be 0 (Dense) or 1 (Square Interpolated), got 7" in text, text
print("test_spherical_mapping: OK")
