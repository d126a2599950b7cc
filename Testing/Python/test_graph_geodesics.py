# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test of the Surfel Graph and Graph Geodesics proxies."""

import numpy as np
from paraview.simple import *  # noqa: F401,F403

import surfelkit_testing as skt

skt.load_plugin(globals())

sphere = SurfelSphere(SubdivisionLevel=4)  # 1,026 surfels on the unit sphere
graph = SurfelGraph(Input=sphere)
g = skt.fetch(graph)
n = g.GetNumberOfPoints()
assert n == 1026, n
edges = g.GetFieldData().GetArray("EdgeCount").GetValue(0)
assert g.GetNumberOfLines() == edges and 3 * n < edges < 20 * n, edges
assert g.GetFieldData().GetArray("ComponentCount").GetValue(0) == 1
edge_length = np.asarray([g.GetCellData().GetArray("EdgeLength").GetValue(i) for i in range(edges)])
assert edge_length.min() > 0 and edge_length.max() < 0.5, (edge_length.min(), edge_length.max())

# Every graph property reaches the filter: each changes the edge count as it should.
def edge_count(source=sphere, **properties):
    g = SurfelGraph(Input=source, **properties)
    return skt.fetch(g).GetFieldData().GetArray("EdgeCount").GetValue(0)


assert edge_count(NeighborCount=8) > edges
# Outliers grow long edges, which the statistical pruning removes.
rough = SurfelSphere(SubdivisionLevel=4, NoiseLevel=100, OutlierFraction=0.05, Seed=3)
pruned = edge_count(rough)
assert edge_count(rough, PruneLongEdges=0) > pruned
assert edge_count(rough, IQRFactor=0.0) < pruned < edge_count(rough, IQRFactor=3.0)
assert edge_count(MaxNormalAngle=5.0) < edges
# Noise tilts chords out of the tangent planes: the tilt test drops the steepest.
assert edge_count(rough, MaxChordTilt=0.0) < pruned < edge_count(rough, MaxChordTilt=90.0)
assert edge_count(MaxNormalAngle=5.0, UseNormals=0) == edges
# On a sphere every pair of neighbours lies as on the two faces of a convex crease: the
# sharp-crease test keeps pairs past a small MaxNormalAngle that the normal test drops.
assert edge_count(MaxNormalAngle=5.0, JoinSharpCreases=0) < edge_count(MaxNormalAngle=5.0) < edges
assert edge_count(UseSurfelRadius=0) < edges  # radii reach past the 4th neighbour here

points = np.asarray(skt.point_array(skt.fetch(sphere), "Normals"))  # unit sphere: normal == position
target = int(np.argmin(points @ points[0]))
geo = GraphGeodesics(Input=graph, SourceIds=[0], TargetId=target)
field = skt.fetch(geo, 0)
distance = np.asarray(skt.point_array(field, "GeodesicDistance"))
exact = np.arccos(np.clip(points @ points[0], -1, 1))
assert distance[0] == 0
mask = exact > 0
rel = (distance[mask] - exact[mask]) / exact[mask]
# graph paths are never shorter than the chordal polyline bound and stay within a few percent
assert rel.min() > -0.02 and np.sqrt(np.mean(rel ** 2)) < 0.05, (rel.min(), np.sqrt(np.mean(rel ** 2)))
assert np.all(np.asarray(skt.point_array(field, "Reachable")) == 1)
path = skt.fetch(geo, 1)
length = path.GetFieldData().GetArray("Length").GetValue(0)
assert abs(length - distance[target]) < 1e-4, (length, distance[target])
ids = [path.GetPointData().GetArray("SurfelId").GetValue(i) for i in range(path.GetNumberOfPoints())]
assert ids[0] == 0 and ids[-1] == target

# Several sources: the distance is to the nearest.
geo2 = GraphGeodesics(Input=sphere, SourceIds=[0, target])
d2 = np.asarray(skt.point_array(skt.fetch(geo2, 0), "GeodesicDistance"))
nearest = np.minimum(exact, np.arccos(np.clip(points @ points[target], -1, 1)))
assert d2[0] == 0 and d2[target] == 0
mask = nearest > 0
rel2 = (d2[mask] - nearest[mask]) / nearest[mask]
assert rel2.min() > -0.02 and np.sqrt(np.mean(rel2 ** 2)) < 0.05, (rel2.min(), np.sqrt(np.mean(rel2 ** 2)))

# Bad input: one clear error naming the problem.
text = skt.expect_error(lambda: GraphGeodesics(Input=sphere, SourceIds=[5000]).UpdatePipeline())
assert "source id 5000 is out of range" in text, text
text = skt.expect_error(lambda: GraphGeodesics(Input=sphere, SourceIds=[0], TargetId=99999).UpdatePipeline())
assert "target id 99999 is out of range" in text, text
text = skt.expect_error(lambda: GraphGeodesics(Input=sphere, SourceIds=[0], TargetId=-5).UpdatePipeline())
assert "target id -5 is out of range" in text, text

# Two disjoint sheets: unreachable surfels are NaN and flagged, the far target is an error.
two = AppendDatasets(Input=[SurfelPlane(), Transform(Input=SurfelPlane())])
two.Input[1].Transform.Translate = [5, 0, 0]
geo3 = GraphGeodesics(Input=ExtractSurface(Input=two), SourceIds=[0])
field3 = None


def update_two_sheets():
    global field3
    field3 = skt.fetch(geo3, 0)


warning = skt.messages(update_two_sheets)
assert "2500 of 5000 surfels are not reachable" in warning, warning
reach = np.asarray(skt.point_array(field3, "Reachable"))
d3 = np.asarray(skt.point_array(field3, "GeodesicDistance"))
half = len(reach) // 2
assert reach[:half].all() and not reach[half:].any(), reach.sum()
assert np.isnan(d3[half:]).all() and np.isfinite(d3[:half]).all()
text = skt.expect_error(lambda: GraphGeodesics(Input=ExtractSurface(Input=two), SourceIds=[0],
                                               TargetId=half + 3).UpdatePipeline())
assert "not reachable" in text, text

# Half the normals turned inward (a pseudo-random pattern): the filters that build the
# eSIG say so, and say it for no consistent input.
flipped = Calculator(Input=sphere, ResultNormals=1, ResultArrayName="Normals",
                     Function="Normals*sign(sin(997*coordsX+991*coordsY+983*coordsZ))")
for make in (lambda source: SurfelGraph(Input=source),
             lambda source: GraphGeodesics(Input=source, SourceIds=[0]),
             lambda source: EnergyGeodesic(Input=source, StartId=0, EndId=1)):
    text = skt.messages(lambda: make(flipped).UpdatePipeline())
    assert "The normals look inconsistently oriented" in text, text
    assert "inconsistently" not in skt.messages(lambda: make(sphere).UpdatePipeline())

# Surfels show as disks of their own radius; outputs without radii (the path) do not.
shown = Show(sphere)
assert shown.Representation == "Point Gaussian", shown.Representation
assert shown.ScaleByArray == 1 and list(shown.SetScaleArray) == ["POINTS", "Radius"], shown.SetScaleArray
assert shown.UseScaleFunction == 0 and shown.GaussianRadius == 1.0 and shown.ShaderPreset == "Plain circle"
assert Show(OutputPort(geo, 1)).ScaleByArray == 0
print("ok")
