# SPDX-License-Identifier: BSD-3-Clause
"""SurfelKit file I/O through the plugin: Surfel PLY Reader/Writer, OFF Reader, PWN Reader.

Exits non-zero (an uncaught AssertionError) on any failure."""
import os
import shutil

import numpy as np
from paraview.simple import *  # noqa: F401,F403 (the proxies land in this namespace)
from vtk.numpy_interface import dataset_adapter as dsa

import surfelkit_testing as skt

skt.load_plugin(globals())

OUT = os.path.join(skt.OUTPUT_DIR, "test_io")
shutil.rmtree(OUT, ignore_errors=True)
os.makedirs(OUT)


def data(name):
    return os.path.join(skt.DATA_DIR, name)


def scratch(name, text=None, binary=None):
    path = os.path.join(OUT, name)
    if text is not None:
        with open(path, "w") as f:
            f.write(text)
    if binary is not None:
        with open(path, "wb") as f:
            f.write(binary)
    return path


def points(dataset):
    return np.asarray(dsa.WrapDataObject(dataset).Points)


def expect_equal(expected, actual, what):
    expected = np.asarray(expected)
    actual = np.asarray(actual)
    if expected.shape != actual.shape or not np.array_equal(expected, actual):
        raise AssertionError("%s: expected %r, got %r" % (what, expected, actual))


def expect_in(part, text, what):
    if part not in text:
        raise AssertionError("%s: %r not in %r" % (what, part, text))


# --- Surfel PLY: read the hand-written ascii file --------------------------------------
EXPECTED_POINTS = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0.1, 0.2, 0.3]], dtype=np.float32)
EXPECTED_NORMALS = np.array([[0, 0, 1], [0, 0, 1], [0.6, 0, 0.8], [0, 1, 0]], dtype=np.float32)
EXPECTED_RADIUS = np.array([0.5, 0.25, 0.125, 2], dtype=np.float32)
EXPECTED_RGB = np.array([[255, 0, 0], [0, 255, 0], [0, 0, 255], [10, 20, 30]], dtype=np.uint8)


def check_surfels(dataset, what):
    if dataset.GetNumberOfPoints() != 4 or dataset.GetNumberOfVerts() != 4:
        raise AssertionError("%s: expected 4 points and 4 vertex cells, got %d and %d"
                             % (what, dataset.GetNumberOfPoints(), dataset.GetNumberOfVerts()))
    expect_equal(EXPECTED_POINTS, points(dataset), what + " points")
    expect_equal(EXPECTED_NORMALS, skt.point_array(dataset, "Normals"), what + " Normals")
    expect_equal(EXPECTED_RADIUS, skt.point_array(dataset, "Radius"), what + " Radius")
    expect_equal(EXPECTED_RGB, skt.point_array(dataset, "RGB"), what + " RGB")
    if dataset.GetPointData().GetArray("quality") is not None:
        raise AssertionError("%s: the unknown property 'quality' should be skipped" % what)
    if dataset.GetPointData().GetNormals() is None or dataset.GetPointData().GetScalars() is None:
        raise AssertionError("%s: Normals and RGB must be the active normals and scalars" % what)


reader = SurfelPLYReader(FileName=data("surfels.ply"))
check_surfels(skt.fetch(reader), "surfels.ply")

# --- Surfel PLY Writer: both file types read back exactly -------------------------------
for file_type, name in ((2, "binary"), (1, "ascii")):
    path = scratch("written-%s.ply" % name)
    writer = SurfelPLYWriter(Input=reader, FileName=path, FileType=file_type)
    writer.UpdatePipeline()
    with open(path, "rb") as f:
        header = f.read(60)
    expect_in(b"format binary_little_endian" if file_type == 2 else b"format ascii", header,
              "written %s header" % name)
    check_surfels(skt.fetch(SurfelPLYReader(FileName=path)), "written %s" % name)
    Delete(writer)

# Without FileType the writer writes binary (little endian), like vtkPLYWriter.
default_path = scratch("written-default.ply")
writer = SurfelPLYWriter(Input=reader, FileName=default_path)
writer.UpdatePipeline()
with open(default_path, "rb") as f:
    expect_in(b"format binary_little_endian 1.0\n", f.read(60), "default file type header")
check_surfels(skt.fetch(SurfelPLYReader(FileName=default_path)), "written by default")
Delete(writer)

# Field data of one value (Surfelize Mesh's record of its mesh) survives the file.
box = SurfelizeMesh(Input=Box(), LatticeSpacing=0.05)
fields_path = scratch("written-fields.ply")
writer = SurfelPLYWriter(Input=box, FileName=fields_path)
writer.UpdatePipeline()
back = skt.fetch(SurfelPLYReader(FileName=fields_path))
for name, value in (("EulerCharacteristic", 2), ("MeshComponents", 1), ("BoundaryEdges", 0),
                    ("SurfelCount", back.GetNumberOfPoints())):
    array = back.GetFieldData().GetArray(name)
    if array is None or array.GetValue(0) != value:
        raise AssertionError("field %s after the PLY file: %r, expected %r"
                             % (name, None if array is None else array.GetValue(0), value))
Delete(writer)

# --- OFF Reader: a closed tetrahedron -----------------------------------------------------
off = skt.fetch(OFFReader(FileName=data("tetrahedron.off")))
if off.GetNumberOfPoints() != 4 or off.GetNumberOfPolys() != 4 or off.GetNumberOfVerts() != 0:
    raise AssertionError("tetrahedron.off: expected 4 points and 4 triangles, got %d points, %d polys"
                         % (off.GetNumberOfPoints(), off.GetNumberOfPolys()))
expect_equal(np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float32), points(off),
             "tetrahedron.off points")
ids = off.GetPolys().GetConnectivityArray()
expect_equal([0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3], [ids.GetValue(i) for i in range(ids.GetNumberOfValues())],
             "tetrahedron.off faces")

# --- PWN Reader: octahedron vertices with normals ----------------------------------------
pwn = skt.fetch(PWNReader(FileName=data("octahedron.pwn")))
if pwn.GetNumberOfPoints() != 6 or pwn.GetNumberOfVerts() != 6:
    raise AssertionError("octahedron.pwn: expected 6 points with vertex cells")
octahedron = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=np.float32)
expect_equal(octahedron, points(pwn), "octahedron.pwn points")
expect_equal(octahedron, skt.point_array(pwn, "Normals"), "octahedron.pwn Normals")

# --- File > Open finds the readers by extension (.ply and .xyz are also claimed by
# ParaView's own PLY and PLOT3D readers, so the GUI asks; only .off and .pwn are ours alone).
for name, proxy_name in (("tetrahedron.off", "OFFReader"), ("octahedron.pwn", "PWNReader")):
    opened = OpenDataFile(data(name))
    if opened is None or opened.GetXMLName() != proxy_name:
        raise AssertionError("OpenDataFile(%s) chose %r" % (name, opened and opened.GetXMLName()))

# --- Errors name the line or the byte offset ----------------------------------------------
with open(data("surfels.ply")) as f:
    lines = f.read().split("\n")
lines[17] = lines[17].replace("0.25", "abc")  # line 18: the second surfel
assert "abc" in lines[17], lines[17]
corrupt = scratch("corrupt.ply", text="\n".join(lines))
text = skt.expect_error(lambda: SurfelPLYReader(FileName=corrupt).UpdatePipeline())
expect_in("line 18", text, "corrupt ascii PLY")
expect_in("'abc'", text, "corrupt ascii PLY")

with open(os.path.join(OUT, "written-binary.ply"), "rb") as f:
    binary = f.read()
body = binary.index(b"end_header\n") + len(b"end_header\n")
truncated = scratch("truncated.ply", binary=binary[:body + 30])
text = skt.expect_error(lambda: SurfelPLYReader(FileName=truncated).UpdatePipeline())
# A surfel is 7 float32 and 3 uchar, 31 bytes: 30 bytes stop just before the first
# surfel's 'blue' byte at body + 30.
expect_in("byte offset %d" % (body + 30), text, "truncated binary PLY")
expect_in("truncated", text, "truncated binary PLY")

bad_off = scratch("bad.off", text="OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n")
text = skt.expect_error(lambda: OFFReader(FileName=bad_off).UpdatePipeline())
expect_in("line 6", text, "bad face index OFF")
expect_in("out of range", text, "bad face index OFF")

bad_pwn = scratch("bad.xyz", text="3\n0 0 0\n1 1 1\n")
text = skt.expect_error(lambda: PWNReader(FileName=bad_pwn).UpdatePipeline())
expect_in("line 1", text, "count mismatch PWN")

missing = os.path.join(OUT, "missing.ply")
text = skt.expect_error(lambda: SurfelPLYReader(FileName=missing).UpdatePipeline())
expect_in("cannot open", text, "missing PLY")

# The writer refuses an empty input and a folder that does not exist, leaving no file.
empty = SurfelPLYReader(FileName=scratch("empty.ply", text="ply\nformat ascii 1.0\nelement vertex 0\n"
                                         "property float x\nproperty float y\nproperty float z\nend_header\n"))
empty_out = os.path.join(OUT, "empty-out.ply")
text = skt.expect_error(lambda: SurfelPLYWriter(Input=empty, FileName=empty_out).UpdatePipeline())
expect_in("no points", text, "empty writer input")
if os.path.exists(empty_out):
    raise AssertionError("the writer left a file for an empty input")

# The writer's error code tells a file it cannot create from data it refuses.
from vtkmodules.vtkCommonMisc import vtkErrorCode  # noqa: E402


def write_and_expect_error(source, path, code):
    writer = SurfelPLYWriter(Input=source, FileName=path)
    text = skt.expect_error(writer.UpdatePipeline)
    got = writer.GetClientSideObject().GetErrorCode()
    if got != code:
        raise AssertionError("writer error code for %s: %d, expected %d" % (path, got, code))
    return text


nowhere = os.path.join(OUT, "no-such-folder", "out.ply")
text = write_and_expect_error(reader, nowhere, vtkErrorCode.CannotOpenFileError)
expect_in("temporary file", text, "writer into a missing folder")
if os.path.exists(os.path.dirname(nowhere)):
    raise AssertionError("the writer created the missing folder")

# No room for the file (played by the process' file size limit, as a full disk): the
# writer says so with OutOfDiskSpaceError, and the file it replaces stays as it was.
import resource  # noqa: E402
import signal  # noqa: E402

no_room = os.path.join(OUT, "no-room.ply")
with open(no_room, "w") as f:
    f.write("old")
big = SurfelSphere(SubdivisionLevel=5)
saved_limit = resource.getrlimit(resource.RLIMIT_FSIZE)
saved_handler = signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
resource.setrlimit(resource.RLIMIT_FSIZE, (4096, saved_limit[1]))
try:
    text = write_and_expect_error(big, no_room, vtkErrorCode.OutOfDiskSpaceError)
finally:
    resource.setrlimit(resource.RLIMIT_FSIZE, saved_limit)
    signal.signal(signal.SIGXFSZ, saved_handler)
expect_in("File too large", text, "writer past the file size limit")
with open(no_room) as f:
    if f.read() != "old":
        raise AssertionError("a write that ran out of room changed the file it was to replace")
if [name for name in os.listdir(OUT) if name.startswith("no-room.ply.tmp.")]:
    raise AssertionError("a write that ran out of room left its temporary file")

# A FileType other than 1 (ASCII) or 2 (binary) is refused, not clamped, and writes nothing.
bad_type = os.path.join(OUT, "bad-type.ply")
text = skt.expect_error(lambda: SurfelPLYWriter(Input=reader, FileName=bad_type, FileType=3).UpdatePipeline())
expect_in("FileType must be 1 (ASCII) or 2 (binary), got 3", text, "writer FileType")
if os.path.exists(bad_type):
    raise AssertionError("the writer wrote a file with a bad FileType")

# What the file could not hold is refused, not dropped or changed: a Normals array of 2
# components, a double coordinate beyond single precision.
from vtkmodules.vtkCommonCore import vtkFloatArray, vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: E402


def producer(points, normal_components=None):
    data = vtkPolyData()
    p = vtkPoints()
    p.SetDataTypeToDouble()
    for xyz in points:
        p.InsertNextPoint(*xyz)
    data.SetPoints(p)
    if normal_components:
        n = vtkFloatArray()
        n.SetName("Normals")
        n.SetNumberOfComponents(normal_components)
        for _ in points:
            n.InsertNextTuple([0.0] * normal_components)
        data.GetPointData().AddArray(n)
    source = TrivialProducer()
    source.GetClientSideObject().SetOutput(data)
    return source


flat = os.path.join(OUT, "flat-normals.ply")
text = skt.expect_error(lambda: SurfelPLYWriter(Input=producer([(0, 0, 0), (1, 0, 0)], 2), FileName=flat).UpdatePipeline())
expect_in("'Normals' array has 2 components, not 3", text, "writer, 2-component normals")
far = os.path.join(OUT, "far.ply")
text = write_and_expect_error(producer([(0, 0, 0), (1e300, 0, 0)]), far, vtkErrorCode.UserError)
expect_in("beyond single precision", text, "writer, coordinate beyond float")
for path in (flat, far):
    if os.path.exists(path):
        raise AssertionError("the writer left %s" % path)
# The same refusal reaches a filter as one error (it once escaped Estimate Surfels'
# error handling and aborted pvpython).
text = skt.expect_error(lambda: EstimateSurfels(Input=producer([(0, 0, 0), (1e300, 0, 0)])).UpdatePipeline())
expect_in("beyond single precision", text, "Estimate Surfels, coordinate beyond float")

print("test_io: all checks passed")
