# SPDX-License-Identifier: BSD-3-Clause
"""pvpython test on real data from libcgal-demo (fetched by scripts/fetch-cgal-data.sh,
named by SURFELKIT_CGAL_DATA; skipped without it): a surfelized mesh whose spikes the
point-set tests take for holes maps through Surfelize Mesh's record of its mesh, also
through a surfel PLY file and after its normals are estimated again, and falls back to
those tests once points are dropped; a noisy scan's geodesics stay near their eSIG paths
on both surface models, and the MLS model without noise handling is reported."""
import os
import tempfile

from paraview.simple import *  # noqa: F401,F403

import surfelkit_testing as skt

cgal = skt.cgal_data()
skt.load_plugin(globals())


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    assert array is not None, "field array %r is missing" % name
    return array.GetValue(0)


# cow.off at 20,000 surfels: 76 surfels on angular gaps, where the point-set boundary
# test allows 40.
cow = SurfelizeMesh(Input=OFFReader(FileName=os.path.join(cgal, "meshes", "cow.off")), SpacingMode="TargetCount",
                    TargetCount=20000)
rms = field(skt.fetch(SphericalMapping(Input=cow, ReferenceCount=30)), "RMSMappingError")
assert rms < 0.125, rms  # measured 0.1175
# The record survives a surfel PLY file: the same floats, the same map.
folder = tempfile.mkdtemp()
writer = SurfelPLYWriter(Input=cow, FileName=os.path.join(folder, "cow.ply"))
writer.UpdatePipeline()
cow_file = SurfelPLYReader(FileName=os.path.join(folder, "cow.ply"))
rms_file = field(skt.fetch(SphericalMapping(Input=cow_file, ReferenceCount=30)), "RMSMappingError")
assert rms_file == rms, (rms_file, rms)
# Normals estimated again keep the points, and with them the record.
reestimated = EstimateSurfels(Input=cow, NeighborCount=20)
assert field(skt.fetch(reestimated), "EulerCharacteristic") == 2
rms_reestimated = field(skt.fetch(SphericalMapping(Input=reestimated, ReferenceCount=30)), "RMSMappingError")
assert rms_reestimated < 0.125, rms_reestimated  # measured 0.1168
# Once points are dropped the field data no longer describes them, and the point-set
# tests are back.
fewer = MaskPoints(Input=cow, OnRatio=2, GenerateVertices=1, MaximumNumberofPoints=100000)
text = skt.expect_error(lambda: SphericalMapping(Input=fewer, ReferenceCount=30).UpdatePipeline())
assert "the rim of a hole" in text or "connected components" in text, text

# blobby.xyz, a noisy scan, measures a noise level of 0.78. Without noise handling, on
# plane-fit normals, the raw MLS model gave a path 2.3 times as long as its eSIG path
# with Brent's line search (whose far trial steps led it off the surfels) and 1.22 times
# with the Wolfe steps; stiff weights without the penalty rounds still lead it away (18
# times), which is reported. On the default quadric normals, fitted to the
# noise-averaged surfels, it gives 1.08 times, and the surfel disks 1.22 times (that eSIG
# path cuts across a gap). The MLS runs skip the multi-resolution rounds (about a
# second each instead of 7-20 s).
reader = PWNReader(FileName=os.path.join(cgal, "points_3", "blobby.xyz"))
blobby = EstimateSurfels(Input=reader)
plane_fit = EstimateSurfels(Input=reader, NormalFit="Plane")
raw = EnergyGeodesic(Input=plane_fit, StartId=0, EndId=3287, SurfaceModel="MLS", NoiseThreshold=-1, MultiResolution=0)
text = skt.messages(lambda: raw.UpdatePipeline())
assert "times as long" not in text, text
ratio = field(skt.fetch(raw), "Length") / field(skt.fetch(raw), "InitialLength")
assert 1.0 < ratio < 1.3, ratio  # measured 1.222
stiff = EnergyGeodesic(Input=plane_fit, StartId=0, EndId=3287, SurfaceModel="MLS", NoiseThreshold=-1,
                       MultiResolution=0, Alpha=100, Beta=100, PenaltyRounds=0)
text = skt.messages(lambda: stiff.UpdatePipeline())
assert "1 of 1 paths came out more than 1.5 times as long as their eSIG initial path" in text, text
for model in ("MLS", "Surfels"):
    g = EnergyGeodesic(Input=blobby, StartId=0, EndId=3287, SurfaceModel=model, MultiResolution=model == "Surfels")
    text = skt.messages(lambda: g.UpdatePipeline())
    assert "times as long" not in text, (model, text)
    path = skt.fetch(g)
    ratio = field(path, "Length") / field(path, "InitialLength")
    # Measured 1.08 (MLS; 1.30 when it widened its bandwidth instead) and 1.22 (Surfels).
    assert 1.0 < ratio < (1.2 if model == "MLS" else 1.4), (model, ratio)
print("test_cgal_data: OK")
