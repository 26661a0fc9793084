# SPDX-License-Identifier: BSD-3-Clause
"""Imports urbanlens from an install prefix (PYTHONPATH set by ctest) and
checks that the package and the UrbanLens libraries it loads both come from
that prefix: the extension modules' relative runpath, not the build tree.

Usage: import_installed.py PREFIX FILE.gml
"""

import os
import sys

prefix = os.path.realpath(sys.argv[1])
import urbanlens  # noqa: E402

assert os.path.realpath(urbanlens.__file__).startswith(prefix + os.sep), urbanlens.__file__
reader = urbanlens.vtkCityGMLBuildingReader()
reader.SetFileName(sys.argv[2])
reader.Update()
assert reader.GetOutput().GetNumberOfCells() > 0
with open("/proc/self/maps", encoding="utf-8") as maps:
    libraries = {line.split()[-1] for line in maps if "libUrbanLens" in line}
assert libraries, "no UrbanLens library loaded"
outside = [l for l in libraries if not os.path.realpath(l).startswith(prefix + os.sep)]
assert not outside, f"loaded from outside the install prefix: {outside}"
print(f"urbanlens from {os.path.dirname(urbanlens.__file__)}; {len(libraries)} libraries from the prefix")
