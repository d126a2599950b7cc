# SPDX-License-Identifier: BSD-3-Clause
"""Shared pieces of the SurfelKit pvpython tests (not a test itself: no test_ prefix).

ctest sets SURFELKIT_PLUGIN to the built plugin and the folders below."""
import os
import sys

PLUGIN = os.environ.get("SURFELKIT_PLUGIN", "")
OUTPUT_DIR = os.environ.get("SURFELKIT_TEST_OUTPUT", ".")
BASELINE_DIR = os.environ.get("SURFELKIT_BASELINE_DIR", ".")
DATA_DIR = os.environ.get("SURFELKIT_DATA_DIR", ".")


# The exit code of a script whose data is not there; ctest reports it as skipped.
SKIPPED = 77


def cgal_data():
    """The data folder of libcgal-demo (SURFELKIT_CGAL_DATA, set by scripts/test.sh after
    scripts/fetch-cgal-data.sh). Exits with SKIPPED when the variable is not set; fails
    when it names no folder."""
    root = os.environ.get("SURFELKIT_CGAL_DATA")
    if not root:
        print("skipped: SURFELKIT_CGAL_DATA is not set (see scripts/fetch-cgal-data.sh)")
        sys.exit(SKIPPED)
    if not os.path.isdir(os.path.join(root, "meshes")):
        sys.exit("SURFELKIT_CGAL_DATA=%r has no meshes folder" % root)
    return root


def load_plugin(namespace):
    """Loads SurfelKit into the caller's namespace (pass globals())."""
    from paraview.simple import LoadPlugin
    if not PLUGIN or not os.path.exists(PLUGIN):
        sys.exit("SURFELKIT_PLUGIN does not name the built plugin: %r" % PLUGIN)
    LoadPlugin(PLUGIN, ns=namespace)


def fetch(proxy, port=0):
    """The proxy's output data object on this process."""
    from paraview import servermanager
    proxy.UpdatePipeline()
    return servermanager.Fetch(proxy, idx=port)


def point_array(dataset, name):
    """A point array as a numpy array (fails loudly when missing)."""
    from vtk.numpy_interface import dataset_adapter as dsa
    array = dsa.WrapDataObject(dataset).PointData[name]
    if array is None or isinstance(array, dsa.VTKNoneArray):
        raise AssertionError("point array %r is missing" % name)
    return array


def messages(make_and_update):
    """Runs a pipeline and returns the text it sent to VTK's output window (errors and
    warnings of SurfelKit algorithms go there)."""
    from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
    previous = vtkOutputWindow.GetInstance()
    capture = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(capture)
    try:
        make_and_update()
    finally:
        vtkOutputWindow.SetInstance(previous)
    return capture.GetOutput()


def expect_error(make_and_update):
    """Runs a pipeline expected to fail; returns the error text it reported.

    A failing SurfelKit algorithm reports through vtkErrorMacro and produces no data, so
    tests check that the message names the problem."""
    text = messages(make_and_update)
    if "ERROR" not in text and "Error" not in text:
        raise AssertionError("expected an error, got none (output: %r)" % text)
    return text
