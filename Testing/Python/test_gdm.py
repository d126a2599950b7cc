# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of the Geodesic Distance Matrix, GDM Dissimilarity and Retrieval Scores
proxies: descriptor layout, invariance, mesh input, a small database and its scores."""
import math
import os
import shutil

import numpy as np
from paraview.simple import *  # noqa: F401,F403

import surfelkit_testing as skt

skt.load_plugin(globals())

M, B = 64, 8
sphere = SurfelSphere(SubdivisionLevel=5)  # 4,098 surfels
gdm = GeodesicDistanceMatrix(Input=sphere, ReferenceCount=M, BinCount=B)
refs, table, image = skt.fetch(gdm, 0), skt.fetch(gdm, 1), skt.fetch(gdm, 2)

# Port 0: M reference points, distinct input ids, spread over the sphere.
assert refs.GetNumberOfPoints() == M and refs.GetNumberOfVerts() == M
ids = np.asarray(skt.point_array(refs, "SurfelId"))
assert len(set(ids.tolist())) == M and ids.min() >= 0 and ids.max() < 4098, ids
pts = np.array([refs.GetPoint(i) for i in range(M)])
closest = min(np.linalg.norm(pts[i] - pts[j]) for i in range(M) for j in range(i))
assert closest > 0.2, closest  # 64 even points on the unit sphere are ~0.44 apart

# Port 1: M x B table of histograms summing to 1 per row, with the descriptor's size.
assert table.GetNumberOfRows() == M and table.GetNumberOfColumns() == B
fd = table.GetFieldData()
assert fd.GetArray("ReferenceCount").GetValue(0) == M and fd.GetArray("BinCount").GetValue(0) == B
hist = np.array([[table.GetColumnByName("Bin%d" % k).GetValue(i) for k in range(B)] for i in range(M)])
assert np.allclose(hist.sum(axis=1), 1.0, atol=1e-5), hist.sum(axis=1)

# Port 2: the normalised M x M matrix: zero diagonal, symmetric, sums to 1; on a sphere
# the mean geodesic distance is pi / 2, so the largest entry is about pi / (pi / 2) = 2
# times the mean (antipodes).
assert image.GetDimensions() == (M, M, 1), image.GetDimensions()
g = np.asarray(image.GetPointData().GetArray("GDM")).reshape(M, M)
assert abs(g.sum() - 1) < 1e-9 and np.all(np.diag(g) == 0) and np.allclose(g, g.T)
ratio = g.max() * M * (M - 1)
assert 1.9 < ratio < 2.15, ratio


def dissimilarity(a, b, **properties):
    d = GDMDissimilarity(Input=a, Source=b, ReferenceCount=M, BinCount=B, **properties)
    return skt.fetch(d, 0).GetFieldData().GetArray("Dissimilarity").GetValue(0), skt.fetch(d, 1)


# Invariance: a rotated, scaled, differently sampled sphere is close; a cylinder is not.
moved = Transform(Input=SurfelSphere(SubdivisionLevel=6, Radius=3.0))
moved.Transform.Rotate = [30, 60, 10]
moved.Transform.Translate = [1, 2, 3]
near, matching = dissimilarity(OutputPort(gdm, 1), ExtractSurface(Input=moved))
cylinder = SurfelCylinder(ResolutionAround=80, ResolutionAlong=80, Diameter=1.0, Height=3.0)
far, _ = dissimilarity(sphere, cylinder)
assert 5 * near < far, (near, far)
# The matching is a permutation of the rows, and its costs add up to the dissimilarity.
rows = [matching.GetColumnByName("SourceRow").GetValue(i) for i in range(M)]
assert sorted(rows) == list(range(M)), rows
cost = sum(matching.GetColumnByName("Cost").GetValue(i) for i in range(M))
assert abs(cost - near) < 1e-9 * max(1, near), (cost, near)
# Scale search compares the same way.
near_s, _ = dissimilarity(sphere, ExtractSurface(Input=moved), HistogramDistance=1)
far_s, _ = dissimilarity(sphere, cylinder, HistogramDistance=1)
assert 0 <= near_s and 2 * near_s < far_s, (near_s, far_s)

# A triangle mesh (no Radius array) is surfelized on the fly and describes the same shape;
# its reference points lie on the mesh sphere (radius 2) but are no input points.
mesh = Sphere(ThetaResolution=40, PhiResolution=40, Radius=2.0)
mesh_refs = skt.fetch(GeodesicDistanceMatrix(Input=mesh, ReferenceCount=M, BinCount=B), 0)
assert mesh_refs.GetNumberOfPoints() == M
assert (np.asarray(skt.point_array(mesh_refs, "SurfelId")) == -1).all()
ref_radii = np.linalg.norm(np.asarray(mesh_refs.GetPoints().GetData()), axis=1)
assert np.all(np.abs(ref_radii - 2.0) < 0.02), (ref_radii.min(), ref_radii.max())
mesh_near, _ = dissimilarity(mesh, sphere)
assert 3 * mesh_near < far, (mesh_near, far)

# A database of six models in two classes, written through DescriptorFileName; ranking,
# all pairs and the retrieval scores.
folder = os.path.join(skt.OUTPUT_DIR, "gdm-database")
shutil.rmtree(folder, ignore_errors=True)
os.makedirs(folder)
models = {
    "sphere-a": SurfelSphere(SubdivisionLevel=4),
    "sphere-b": SurfelSphere(SubdivisionLevel=5, Radius=2.0),
    "sphere-c": SurfelSphere(SubdivisionLevel=5, NoiseLevel=20, Seed=4),
    "cylinder-a": SurfelCylinder(ResolutionAround=60, ResolutionAlong=60, Diameter=1.0, Height=3.0),
    "cylinder-b": SurfelCylinder(ResolutionAround=80, ResolutionAlong=80, Diameter=2.0, Height=6.0),
    "cylinder-c": SurfelCylinder(ResolutionAround=70, ResolutionAlong=90, Diameter=1.0, Height=3.0, Seed=2),
}
for name, source in models.items():
    writer = GeodesicDistanceMatrix(Input=source, ReferenceCount=M, BinCount=B,
                                    DescriptorFileName=os.path.join(folder, name + ".gdm"))
    writer.UpdatePipeline()
assert sorted(os.listdir(folder)) == sorted(n + ".gdm" for n in models), os.listdir(folder)

query = GDMDissimilarity(Input=SurfelSphere(SubdivisionLevel=5, Radius=0.5), DatabaseDirectory=folder)
ranked = skt.fetch(query, 0)
names = [ranked.GetColumnByName("Name").GetValue(i) for i in range(ranked.GetNumberOfRows())]
values = [ranked.GetColumnByName("Dissimilarity").GetValue(i) for i in range(len(names))]
assert len(names) == 6 and all(n.startswith("sphere") for n in names[:3]), names
assert values == sorted(values), values

cla = os.path.join(folder, "classes.cla")
with open(cla, "w") as f:
    f.write("PSB 1\n2 6\n\nsphere 0 3\nsphere-a\nsphere-b\nsphere-c\n\ncylinder 0 3\ncylinder-a\ncylinder-b\ncylinder-c\n")
pairs = GDMDissimilarity(DatabaseDirectory=folder, AllPairs=1)
matrix = skt.fetch(pairs, 0)
assert matrix.GetNumberOfRows() == 6 and matrix.GetNumberOfColumns() == 7
scores = RetrievalScores(Input=pairs, ClassificationFile=cla)
per_query = skt.fetch(scores, 0)
assert per_query.GetNumberOfRows() == 6
avg = per_query.GetFieldData()
for name in ("NearestNeighbor", "FirstTier", "SecondTier", "DCG", "P50", "P100"):
    assert abs(avg.GetArray(name).GetValue(0) - 1.0) < 1e-12, (name, avg.GetArray(name).GetValue(0))
# E-measure of the first 32 (here all 5 others): P = 2/5, R = 1.
assert abs(avg.GetArray("EMeasure").GetValue(0) - 4.0 / 7.0) < 1e-12
curve = skt.fetch(scores, 1)
assert curve.GetNumberOfRows() == 20
picture = skt.fetch(scores, 2)
assert picture.GetDimensions() == (6, 6, 1)
grey = np.asarray(picture.GetPointData().GetArray("Distance")).reshape(6, 6)
assert grey.max() == 255 and np.all(np.diag(grey) == 0)
assert grey[:3, :3].max() < grey[:3, 3:].min(), grey  # dark diagonal blocks

# A model the classification does not name is left out, with a warning that names it.
partial = os.path.join(folder, "partial.cla")
with open(partial, "w") as f:
    f.write("PSB 1\n2 5\n\nsphere 0 2\nsphere-a\nsphere-b\n\ncylinder 0 3\ncylinder-a\ncylinder-b\ncylinder-c\n")
fewer = RetrievalScores(Input=pairs, ClassificationFile=partial, MinOtherMembers=1)
text = skt.messages(lambda: fewer.UpdatePipeline())
assert "1 of the 6 models are not in the classification file (sphere-c)" in text, text
assert skt.fetch(fewer, 0).GetNumberOfRows() == 5
complete = RetrievalScores(Input=pairs, ClassificationFile=cla)
assert "not in the classification" not in skt.messages(lambda: complete.UpdatePipeline())

# Bad input: one clear error each.
cloud = PointSource(NumberOfPoints=500)  # points without normals, radii or faces
text = skt.expect_error(lambda: GeodesicDistanceMatrix(Input=cloud).UpdatePipeline())
assert "Geodesic Distance Matrix" in text and "Normals" in text, text
text = skt.expect_error(lambda: GDMDissimilarity(Input=gdm, Source=OutputPort(gdm, 1)).UpdatePipeline())
assert "reference points of a Geodesic Distance Matrix" in text and "output port 1" in text, text
text = skt.expect_error(lambda: GDMDissimilarity(Input=OutputPort(gdm, 1)).UpdatePipeline())
assert "Source input is missing" in text, text
text = skt.expect_error(lambda: GDMDissimilarity(Input=sphere, DatabaseDirectory="/nonexistent").UpdatePipeline())
assert "cannot be read" in text, text
text = skt.expect_error(lambda: GeodesicDistanceMatrix(Input=sphere, ReferenceCount=5000).UpdatePipeline())
assert "exceeds the 4098 surfels" in text, text
text = skt.expect_error(lambda: GeodesicDistanceMatrix(Input=sphere, HistogramRange=0).UpdatePipeline())
assert "HistogramRange must be a positive number" in text, text
# A failed run leaves all three outputs empty, without the field data VTK passes on from
# the input (each port is requested in turn, the later ones after the failure).
failed = GeodesicDistanceMatrix(Input=SurfelizeMesh(Input=Sphere()), HistogramRange=0)
skt.expect_error(lambda: failed.UpdatePipeline())
for port in range(3):
    out = skt.fetch(failed, port)
    assert out.GetFieldData().GetNumberOfArrays() == 0, (port, out.GetFieldData().GetNumberOfArrays())
unset = GeodesicDistanceMatrix(Input=sphere, BinCount=0)
text = skt.expect_error(lambda: unset.UpdatePipeline())
assert "BinCount (B) must lie in 1..4096, got 0" in text, text
assert text.count("BinCount (B)") == 1, text  # once, though the pipeline asks twice
unset.BinCount = 16  # mended: it runs again
assert skt.fetch(unset, 1).GetNumberOfColumns() > 0
text = skt.expect_error(lambda: GDMDissimilarity(Input=sphere, Source=sphere, ReferenceCount=1).UpdatePipeline())
assert "ReferenceCount (M) must be at least 2, got 1" in text, text
text = skt.expect_error(lambda: RetrievalScores(Input=pairs, ClassificationFile=cla, RecallSteps=0).UpdatePipeline())
assert "RecallSteps" in text, text
text = skt.expect_error(lambda: GeodesicDistanceMatrix(Input=sphere, Sampling=-1).UpdatePipeline())
assert "Sampling must be 0 (Farthest Point) or 1 (Dart Throwing), got -1" in text, text
text = skt.expect_error(lambda: RetrievalScores(Input=pairs).UpdatePipeline())
assert "ClassificationFile" in text, text
for name, value, expected in [
        ("PoissonRadius", -1, "PoissonRadius must be 0 (estimated) or a positive length, got -1"),
        ("GraphSurfelLimit", -5, "GraphSurfelLimit must be 0 (never thin) or a surfel count, got -5"),
        ("NeighborCount", 65, "NeighborCount must lie in 1..64, got 65")]:
    text = skt.expect_error(lambda: GeodesicDistanceMatrix(Input=sphere, **{name: value}).UpdatePipeline())
    assert expected in text, (name, text)
print("test_gdm: ok (near %.4g, far %.4g)" % (near, far))
