# SPDX-License-Identifier: BSD-3-Clause
"""Reads back what Examples/Python/surfelize_folder.py wrote for the three meshes its test
makes (Examples/CMakeLists.txt) and checks them against the meshes: closed and of one
piece (Surfelize Mesh's record, kept by the PLY file), every crease edge found, every
surfel on the surface with a unit normal and a radius, the pyramid's colours kept.

    pvpython check_surfelize_folder.py OUT_FOLDER"""
import os
import sys

import numpy as np
from paraview.simple import *  # noqa: F401,F403

import surfelkit_testing as skt

skt.load_plugin(globals())
out = sys.argv[1]


def read(name):
    data = skt.fetch(SurfelPLYReader(FileName=os.path.join(out, name + ".ply")))
    fields = {data.GetFieldData().GetArrayName(a): data.GetFieldData().GetArray(a).GetValue(0)
              for a in range(data.GetFieldData().GetNumberOfArrays())}
    points = np.asarray(data.GetPoints().GetData(), dtype=float)
    normals = np.asarray(skt.point_array(data, "Normals"), dtype=float)
    radii = np.asarray(skt.point_array(data, "Radius"), dtype=float)
    assert fields["SurfelCount"] == len(points), (name, fields["SurfelCount"], len(points))
    assert fields["EulerCharacteristic"] == 2 and fields["MeshComponents"] == 1, (name, fields)
    assert fields["BoundaryEdges"] == 0 and fields["NonManifoldEdges"] == 0, (name, fields)
    assert np.allclose(np.linalg.norm(normals, axis=1), 1, atol=1e-5), name
    assert np.all(radii > 0), name
    return data, fields, points


# The unit cube [0, 1]^3 as a triangle soup: welded into one closed piece; its 12 edges
# are creases, the faces' diagonals are not.
_, fields, points = read("cube")
assert fields["CreaseEdges"] == 12, fields["CreaseEdges"]
assert np.allclose(np.abs(points - 0.5).max(axis=1), 0.5, atol=1e-5), "a cube surfel off the cube's faces"
# The tetrahedron of Testing/Data: 6 creases, every surfel on one of its 4 planes.
_, fields, points = read("tetrahedron")
assert fields["CreaseEdges"] == 6, fields["CreaseEdges"]
mesh = skt.fetch(OFFReader(FileName=os.path.join(skt.DATA_DIR, "tetrahedron.off")))
corners = np.asarray(mesh.GetPoints().GetData(), dtype=float)
planes = []
for face in ((0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)):
    a, b, c = corners[list(face)]
    n = np.cross(b - a, c - a)
    planes.append((n / np.linalg.norm(n), a))
off_plane = np.min([np.abs((points - a) @ n) for n, a in planes], axis=0)
assert off_plane.max() < 1e-5, off_plane.max()
# The pyramid: a square base (one quad) and 4 triangles, 8 creases, colours from its
# vertices.
data, fields, points = read("pyramid")
assert fields["CreaseEdges"] == 8, fields["CreaseEdges"]
rgb = np.asarray(skt.point_array(data, "RGB"))
assert rgb.shape == (len(points), 3) and len(np.unique(rgb, axis=0)) > 5, rgb.shape
print("check_surfelize_folder: OK")
