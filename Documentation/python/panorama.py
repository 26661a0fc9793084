#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The MCOP panorama of a CityGML building from Python, with its G-buffers.

    python3 panorama.py FILE.gml OUTPUT_DIR [BUILDING_INDEX]

Writes OUTPUT_DIR/panorama.png (the colour image) and
OUTPUT_DIR/world_position.npy (x, y, z per pixel in the reader's local
frame, NaN on background) and prints what each camera sees. Rendering needs
an X server (xvfb-run -a python3 panorama.py ...).
"""

import os
import sys

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkIOImage import vtkPNGWriter

from urbanlens import (
    vtkCityGMLBuildingReader,
    vtkCityGMLTriangulator,
    vtkFacadeExtractor,
    vtkMCOPCameraRig,
    vtkMCOPPanorama,
)


def main(path, output_dir, building=0):
    reader = vtkCityGMLBuildingReader()
    reader.SetFileName(path)

    # Façades (port 1: one row per planar façade) and the camera rig: one
    # orthographic camera per façade of the chosen building.
    facades = vtkFacadeExtractor()
    facades.SetInputConnection(reader.GetOutputPort())
    rig = vtkMCOPCameraRig()
    rig.SetInputConnection(facades.GetOutputPort(1))
    rig.SetBuildingIndex(building)
    rig.SetMaximumSize(1200)

    # The panorama renders triangles: the reader's polygons triangulated.
    triangles = vtkCityGMLTriangulator()
    triangles.SetInputConnection(reader.GetOutputPort())
    panorama = vtkMCOPPanorama()
    panorama.SetInputConnection(0, triangles.GetOutputPort())
    panorama.SetCameraRigConnection(rig.GetOutputPort())
    panorama.Update()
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
    sys.exit(main(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv) == 4 else 0))
