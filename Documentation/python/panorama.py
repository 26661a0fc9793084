#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The MCOP panorama of a CityGML building from Python, with its G-buffers.

    python3 panorama.py FILE.gml OUTPUT_DIR [BUILDING]

BUILDING is the building's index in the file (0, the default, is the first)
or its gml:id. Writes OUTPUT_DIR/panorama.png (the colour image, with the
CLI's façade ticks and ring labels) and OUTPUT_DIR/world_position.npy (x, y,
z per pixel in the reader's local frame, NaN on background) and prints what
each camera sees. A building the file does not have, or a failed update, is
one "panorama.py: error: ..." line and exit status 1. Rendering needs an X
server (xvfb-run -a python3 panorama.py ...).
"""

import os
import sys

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkIOImage import vtkPNGWriter

from urbanlens import (
    vtkCityGMLBuildingReader,
    vtkCityGMLTriangulator,
    vtkFacadeExtractor,
    vtkMCOPCameraRig,
    vtkMCOPPanorama,
    vtkPanoramaLayoutMarks,
)


class Errors:
    """Collects the ErrorEvents of the algorithms it watches.

    With an observer, VTK passes an error to it instead of printing it, and
    the script decides what the user sees.
    """

    def __init__(self):
        self.messages = []

    def watch(self, algorithm):
        algorithm.AddObserver(vtkCommand.ErrorEvent, self._collect)
        # The executive's "returned failure for request" dump that follows
        # an algorithm's error only repeats it: observed, so not printed.
        algorithm.GetExecutive().AddObserver(vtkCommand.ErrorEvent, lambda *args: None)

    def _collect(self, caller, event, message=None):
        # VTK's text is "ERROR: In FILE, line N\nCLASS (ADDRESS): message".
        self.messages.append(str(message).split("): ", 1)[-1].strip())

    _collect.CallDataType = "string0"


def fail(message):
    print(f"panorama.py: error: {message}", file=sys.stderr)
    return 1


def building_index(reader, building):
    """The index of `building` (an index, or a gml:id looked up in the
    reader's BuildingIds field array: index i is the i-th building), or None."""
    if building.isdigit():
        return int(building)  # an index past the last building fails the rig's update
    ids = reader.GetOutput().GetFieldData().GetAbstractArray("BuildingIds")
    names = [ids.GetValue(i) for i in range(ids.GetNumberOfValues())] if ids else []
    return names.index(building) if building in names else None


def main(path, output_dir, building="0"):
    errors = Errors()
    reader = vtkCityGMLBuildingReader()
    reader.SetFileName(path)
    errors.watch(reader)
    # UpdatePiece returns 0 when the update failed; Update() returns nothing.
    if not reader.UpdatePiece(0, 1, 0) or errors.messages:
        return fail("; ".join(errors.messages) or f"cannot read {path}")
    # Buildings are numbered in file order; BuildingIds holds their gml:ids.
    index = building_index(reader, building)
    if index is None:
        return fail(f"{path} has no building '{building}'")

    # Façades (port 1: one row per planar façade) and the camera rig: one
    # orthographic camera per façade of the chosen building.
    facades = vtkFacadeExtractor()
    facades.SetInputConnection(reader.GetOutputPort())
    rig = vtkMCOPCameraRig()
    rig.SetInputConnection(facades.GetOutputPort(1))
    rig.SetBuildingIndex(index)
    rig.SetMaximumSize(1200)

    # The panorama renders triangles: the reader's polygons triangulated.
    triangles = vtkCityGMLTriangulator()
    triangles.SetInputConnection(reader.GetOutputPort())
    panorama = vtkMCOPPanorama()
    panorama.SetInputConnection(0, triangles.GetOutputPort())
    panorama.SetCameraRigConnection(rig.GetOutputPort())
    # The ticks at the façade boundaries and the ring labels the CLI draws.
    marks = vtkPanoramaLayoutMarks()
    panorama.SetLayoutMarks(marks)
    for algorithm in (facades, rig, triangles, panorama):
        errors.watch(algorithm)
    if not panorama.UpdatePiece(0, 1, 0) or errors.messages:
        return fail("; ".join(errors.messages) or "the panorama could not be rendered")
    image = panorama.GetOutput()

    os.makedirs(output_dir, exist_ok=True)
    writer = vtkPNGWriter()
    writer.SetInputData(image)
    writer.SetFileName(os.path.join(output_dir, "panorama.png"))
    writer.Write()

    width, height, _ = image.GetDimensions()
    points = image.GetPointData()
    position = numpy_support.vtk_to_numpy(points.GetArray("WorldPosition")).reshape(height, width, 3)
    camera = numpy_support.vtk_to_numpy(points.GetArray("CameraId")).reshape(height, width)
    np.save(os.path.join(output_dir, "world_position.npy"), position)

    origin = reader.GetLocalOrigin()
    print(f"{os.path.basename(path)}: local origin {origin}, panorama {width} x {height} pixels")
    cameras = rig.GetOutput()
    facade_rows = numpy_support.vtk_to_numpy(cameras.GetColumnByName("FacadeRow"))
    facade_table = facades.GetFacadeTable()
    for k, row in enumerate(facade_rows):
        seen = position[camera == k]
        if len(seen) == 0:
            continue
        lowest, highest = np.nanmin(seen[:, 2]), np.nanmax(seen[:, 2])
        wall = facade_table.GetValueByName(int(row), "Width").ToDouble()
        print(f"  camera {k}: façade {row} ({wall:.1f} m wide), {len(seen)} pixels, "
              f"heights {lowest:.2f} to {highest:.2f} m")
    return 0


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    sys.exit(main(*sys.argv[1:]))
