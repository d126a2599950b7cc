# SPDX-License-Identifier: BSD-3-Clause
"""Compares a rendered PNG with its baseline the way VTK's regression tests do (vtkTesting:
the smallest summed colour difference over small shifts, against a threshold), so an
example's picture is checked as the C++ image tests are.

    pvpython compare_image.py IMAGE.png BASELINE.png [--threshold T] [--temp DIR]

Exit 0 when they match. The difference image goes to DIR (default: IMAGE's folder). A
missing baseline fails and names the image to copy there once it has been looked at."""
import argparse
import os
import sys

from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.vtkTestingRendering import vtkTesting

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("image")
parser.add_argument("baseline")
parser.add_argument("--threshold", type=float, default=10.0, help="vtkTesting threshold (default 10)")
parser.add_argument("--temp", help="folder for the difference image")
args = parser.parse_args()
# vtkTesting reads a relative baseline path below VTK's data root.
args.image, args.baseline = os.path.abspath(args.image), os.path.abspath(args.baseline)

for path, what in ((args.image, "rendered image"), (args.baseline, "baseline")):
    if not os.path.isfile(path):
        hint = " (copy %s there once it looks right)" % args.image if what == "baseline" else ""
        sys.exit("compare_image: no %s %s%s" % (what, path, hint))

reader = vtkPNGReader()
reader.SetFileName(args.image)
reader.Update()
testing = vtkTesting()
for flag, value in (("-V", args.baseline), ("-T", args.temp or os.path.dirname(args.image))):
    testing.AddArgument(flag)
    testing.AddArgument(value)
result = testing.RegressionTest(reader, args.threshold)
if result != vtkTesting.PASSED:
    sys.exit("compare_image: %s differs from %s (vtkTesting result %d, threshold %g)"
             % (args.image, args.baseline, result, args.threshold))
print("compare_image: %s matches %s" % (args.image, args.baseline))
