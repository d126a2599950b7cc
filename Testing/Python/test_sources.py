# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of the Surfel Sphere/Plane/Cylinder sources and Estimate Surfels."""
import math

import numpy as np
from paraview.simple import *  # noqa: F401,F403

import surfelkit_testing as skt

skt.load_plugin(globals())


def surfels(proxy):
    data = skt.fetch(proxy)
    n = data.GetNumberOfPoints()
    assert data.GetNumberOfVerts() == n, (data.GetNumberOfVerts(), n)
    normals = np.asarray(skt.point_array(data, "Normals"))
    radius = np.asarray(skt.point_array(data, "Radius"))
    xyz = np.asarray([data.GetPoint(i) for i in range(n)])
    assert data.GetPointData().GetNormals().GetName() == "Normals"
    return data, xyz, normals, radius


# Sphere: 4 * 4^level + 2 surfels on the sphere, radial normals.
sphere = SurfelSphere()
# The perturbation properties come from the shared base proxy (surfelkit_base,
# AnalyticSurfelSourceBase): every source must still have them, and their group.
for source in (sphere, SurfelPlane(), SurfelCylinder()):
    listed = source.ListProperties()
    for name in ("NoiseLevel", "NormalJitter", "OutlierFraction", "Seed"):
        assert name in listed, (source.GetXMLName(), name, listed)
    groups = [source.SMProxy.GetPropertyGroup(i).GetXMLLabel()
              for i in range(source.SMProxy.GetNumberOfPropertyGroups())]
    assert "Perturbation" in groups, (source.GetXMLName(), groups)
_, xyz, normals, radius = surfels(sphere)
assert len(xyz) == 4098, len(xyz)
assert np.allclose(np.linalg.norm(xyz, axis=1), 1.0, atol=1e-6)
assert np.allclose(normals, xyz, atol=1e-6)
assert radius.min() > 0
for level, count in [(3, 258), (4, 1026), (7, 65538)]:
    sphere.SubdivisionLevel = level
    assert skt.fetch(sphere).GetNumberOfPoints() == count, level
sphere.SubdivisionLevel = 3
sphere.Radius = 2.0
_, xyz, _, _ = surfels(sphere)
assert np.allclose(np.linalg.norm(xyz, axis=1), 2.0, atol=1e-5)

# Noise is bounded by NoiseLevel percent of the radius and reproducible per seed.
sphere.Radius = 1.0
sphere.NoiseLevel = 50
sphere.Seed = 3
_, a, _, r = surfels(sphere)
shift = np.abs(np.linalg.norm(a, axis=1) - 1) / r
assert shift.max() <= 0.5 + 1e-5 and shift.max() > 0.45, shift.max()
_, b, _, _ = surfels(sphere)
assert np.array_equal(a, b)
sphere.Seed = 4
_, c, _, _ = surfels(sphere)
assert not np.array_equal(a, c)
sphere.OutlierFraction = 0.1
assert skt.fetch(sphere).GetNumberOfPoints() == 258 + round(0.1 * 258)

# Plane: a 50 x 50 grid of the unit square, normals +z, radius the cell diagonal.
plane = SurfelPlane()
_, xyz, normals, radius = surfels(plane)
assert len(xyz) == 2500
assert np.allclose(xyz[:, 2], 0) and np.allclose(normals, [0, 0, 1])
assert np.isclose(xyz[:, 0].max() - xyz[:, 0].min(), 1.0, atol=1e-6)
assert np.isclose(radius.max(), math.sqrt(2) / 49, atol=1e-6)
plane.Resolution = [100, 100]
assert skt.fetch(plane).GetNumberOfPoints() == 10000
plane.NormalJitter = 10
_, _, normals, _ = surfels(plane)
tilt = np.degrees(np.arccos(np.clip(normals[:, 2], -1, 1)))
assert tilt.max() <= 10 + 1e-3 and tilt.max() > 9, tilt.max()

# Cylinder: the thesis' 5,002-surfel 50 m cylinder, outward normals.
cylinder = SurfelCylinder()
_, xyz, normals, radius = surfels(cylinder)
assert len(xyz) == 5002
assert np.allclose(np.hypot(xyz[:, 0], xyz[:, 1]), 25, atol=1e-4)
assert np.allclose(normals[:, :2] * 25, xyz[:, :2], atol=1e-3) and np.allclose(normals[:, 2], 0)
assert np.isclose(xyz[:, 2].max() - xyz[:, 2].min(), 50, atol=1e-4)
cylinder.ResolutionAround = 201
cylinder.ResolutionAlong = 60
cylinder.Diameter = 30
cylinder.Height = 30
assert skt.fetch(cylinder).GetNumberOfPoints() == 12060

# Estimate Surfels on the bare points of a sphere: radial, outward normals again.
sphere = SurfelSphere(SubdivisionLevel=5)
bare = PassArrays(Input=sphere)
bare.PointDataArrays = []
bare.CellDataArrays = []
bare_data = skt.fetch(bare)
assert bare_data.GetPointData().GetArray("Normals") is None
# An extra point array must survive the filter.
tagged = Calculator(Input=bare, ResultArrayName="Height", Function="coordsZ")
estimate = EstimateSurfels(Input=tagged)
data, xyz, normals, radius = surfels(estimate)
assert len(xyz) == 4098
cosine = np.sum(normals * xyz, axis=1) / np.linalg.norm(xyz, axis=1)
assert cosine.min() > math.cos(math.radians(3)), cosine.min()
assert radius.min() > 0
assert np.allclose(np.asarray(skt.point_array(data, "Height")), xyz[:, 2], atol=1e-6)
estimate.NeighborCount = 20
_, _, normals20, _ = surfels(estimate)
assert np.sum(normals20 * xyz, axis=1).min() > 0
# The quadric fit (default) is closer to the sphere's normals than the PCA plane's.
estimate.NeighborCount = 10
estimate.NormalFit = "Plane"
_, _, plane_normals, _ = surfels(estimate)
plane_error = np.mean(np.arccos(np.clip(np.sum(plane_normals * xyz, axis=1) / np.linalg.norm(xyz, axis=1), -1, 1)))
quadric_error = np.mean(np.arccos(np.clip(cosine, -1, 1)))
assert quadric_error < 0.5 * plane_error, (quadric_error, plane_error)
estimate.NormalFit = 5
text = skt.expect_error(lambda: estimate.UpdatePipeline())
assert "NormalFit" in text, text
estimate.NormalFit = "Quadric"

# Points scattered by about their spacing: the PCA normals are unreliable, and the filter
# says so (a clean sphere, above, does not).
# (300 %: the thesis' 100 % noise reads 0.56, under the 0.6 of the warning.)
noisy = PassArrays(Input=SurfelSphere(SubdivisionLevel=5, NoiseLevel=300, Seed=1))
noisy.PointDataArrays = []
noisy.CellDataArrays = []
text = skt.messages(lambda: EstimateSurfels(Input=noisy).UpdatePipeline())
assert "the normals are unreliable: the neighbourhoods of NeighborCount 10 points" in text, text
assert "unreliable" not in skt.messages(lambda: EstimateSurfels(Input=tagged).UpdatePipeline())
# NeighborCount 0 chooses a count from the points: more on the noisy sphere (whose
# thickness then drops under the warning's 0.6), 10 on the clean one.
chosen = skt.fetch(EstimateSurfels(Input=noisy, NeighborCount=0))
used = chosen.GetFieldData().GetArray("NeighborCountUsed").GetValue(0)
assert used > 10 and chosen.GetFieldData().GetArray("MedianThickness").GetValue(0) <= 0.6, used
assert skt.fetch(EstimateSurfels(Input=tagged, NeighborCount=0)).GetFieldData().GetArray("NeighborCountUsed").GetValue(0) == 10

# Errors: too few points for the neighbourhood, and a bad generator parameter.
few = SurfelSphere(SubdivisionLevel=0)  # 6 points
text = skt.expect_error(lambda: EstimateSurfels(Input=few, NeighborCount=10).UpdatePipeline())
assert "fewer than" in text, text
dup = AppendDatasets(Input=[few, few])
text = skt.expect_error(lambda: EstimateSurfels(Input=dup, NeighborCount=3, RadiusNeighbor=2).UpdatePipeline())
assert "same position" in text and "points 0 and 6" in text, text
# Out-of-range generator properties are refused with the value given, not clamped to a
# neighbouring valid one (level 12 used to give level 9's million surfels silently).
for make, expected in [
        (lambda: SurfelSphere(SubdivisionLevel=12), "subdivision level must be between 0 and 9, got 12"),
        (lambda: SurfelSphere(Radius=0), "radius must be a positive finite number, got 0"),
        (lambda: SurfelSphere(NoiseLevel=-5), "NoiseLevel must be between 0 and 1000 %, got -5"),
        (lambda: SurfelSphere(NormalJitter=200), "NormalJitter must be between 0 and 180 degrees, got 200"),
        (lambda: SurfelPlane(OutlierFraction=-0.5), "OutlierFraction must be between 0 and 10 (outliers per sample), got -0.5"),
        (lambda: SurfelSphere(OutlierFraction=1e9), "OutlierFraction must be between 0 and 10"),
        (lambda: SurfelPlane(Size=1e39), "infinite coordinate; the size or NoiseLevel takes the surfels out of single"),
        (lambda: SurfelPlane(Size=1e-50), "not a positive finite number; the size or NoiseLevel takes the surfels out"),
        (lambda: SurfelPlane(Size=1e-20), "diagonal of 1.41e-20, outside 1e-15 .. 1e18"),
        (lambda: SurfelSphere(NoiseLevel=1e6), "NoiseLevel must be between 0 and 1000 %, got 1e+06"),
        (lambda: SurfelPlane(Size=-1), "size must be a positive finite number, got -1"),
        (lambda: SurfelCylinder(ResolutionAround=2), "at least 3 samples around"),
        (lambda: SurfelCylinder(Height=0), "height must be a positive finite number, got 0")]:
    text = skt.expect_error(lambda: make().UpdatePipeline())
    assert expected in text, (expected, text)
# A negative Seed is a seed like any other (its 32-bit pattern, as in the other filters).
_, negative, _, _ = surfels(SurfelSphere(SubdivisionLevel=3, NoiseLevel=50, Seed=-1))
_, zero, _, _ = surfels(SurfelSphere(SubdivisionLevel=3, NoiseLevel=50, Seed=0))
_, again, _, _ = surfels(SurfelSphere(SubdivisionLevel=3, NoiseLevel=50, Seed=-1))
assert np.array_equal(negative, again) and not np.array_equal(negative, zero)
print("test_sources: ok")
