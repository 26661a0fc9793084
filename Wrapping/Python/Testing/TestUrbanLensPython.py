# SPDX-License-Identifier: BSD-3-Clause
"""The Python wrapping end to end: a CityGML file read, its façades
extracted, the panorama rendered and its G-buffers checked against the
camera and façade tables, and the city view rendered once.

Usage: TestUrbanLensPython.py DATA_DIR

The expectations come from the tables (the rig's orthographic cameras, the
extractor's façade planes) and from VTK's plain renderer, never from the
pass under test. Exits non-zero on the first failed check.
"""

import os
import re
import sys
import unittest

import numpy as np
from vtkmodules.util import numpy_support
from vtkmodules.vtkCommonCore import vtkFloatArray
from vtkmodules.vtkRenderingCore import (
    vtkActor,
    vtkPolyDataMapper,
    vtkRenderWindow,
    vtkRenderer,
)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the OpenGL factory)

import urbanlens
import urbanlens.IO
from urbanlens import (
    vtkCityGMLBuildingReader,
    vtkCityGMLTriangulator,
    vtkCityView,
    vtkFacadeExtractor,
    vtkMCOPCameraRig,
    vtkMCOPPanorama,
)

DATA_DIR = None
# The SIG3D house: one building, planar walls, known to the C++ tests.
HOUSE = "Building_LOD2-EPSG25832.gml"


def column(table, name):
    return numpy_support.vtk_to_numpy(table.GetColumnByName(name))


class Pipeline:
    """Reader -> extractor -> rig, and reader -> triangulator, as in C++."""

    def __init__(self, name, max_size=600):
        self.reader = vtkCityGMLBuildingReader()
        self.reader.SetFileName(os.path.join(DATA_DIR, name))
        self.extractor = vtkFacadeExtractor()
        self.extractor.SetInputConnection(self.reader.GetOutputPort())
        self.triangulator = vtkCityGMLTriangulator()
        self.triangulator.SetInputConnection(self.reader.GetOutputPort())
        self.rig = vtkMCOPCameraRig()
        self.rig.SetInputConnection(self.extractor.GetOutputPort(1))
        self.rig.SetMaximumSize(max_size)
        self.rig.SetBuildingIndex(0)


class Wrapping(unittest.TestCase):
    def test_every_module_is_importable(self):
        for short in ("Core", "IO", "Facades", "Rendering", "Thematic", "Interaction", "CityView", "Session"):
            self.assertTrue(hasattr(urbanlens, short), short)
        self.assertIs(urbanlens.IO.vtkCityGMLBuildingReader, vtkCityGMLBuildingReader)
        # Wrapped classes derive from VTK's own Python types.
        from vtkmodules.vtkCommonExecutionModel import vtkImageAlgorithm

        self.assertTrue(issubclass(vtkMCOPPanorama, vtkImageAlgorithm))

    def test_reader_and_local_origin(self):
        p = Pipeline(HOUSE)
        p.reader.Update()
        output = p.reader.GetOutput()
        self.assertGreater(output.GetNumberOfCells(), 0)
        # The size hint makes the origin a 3-tuple; it is the field data's
        # Origin (the georeference the reader wrote).
        origin = p.reader.GetLocalOrigin()
        self.assertEqual(len(origin), 3)
        field = numpy_support.vtk_to_numpy(output.GetFieldData().GetArray("Origin")).ravel()
        np.testing.assert_allclose(origin, field, rtol=0, atol=1e-9)
        # Independently of the reader: the file's first coordinate triple,
        # moved by the origin, lies inside the output's bounds (a UTM file:
        # metres, unit factor 1).
        with open(os.path.join(DATA_DIR, HOUSE), encoding="utf-8") as f:
            first = re.search(r"<gml:pos(?:List)?[^>]*>\s*([-0-9.eE+ \t\n]+)<", f.read())
        xyz = np.array([float(v) for v in first.group(1).split()[:3]]) - np.array(origin)
        b = output.GetBounds()
        for a in range(3):
            self.assertTrue(b[2 * a] - 1e-3 <= xyz[a] <= b[2 * a + 1] + 1e-3, (a, xyz, b))
        self.assertGreater(abs(origin[0]) + abs(origin[1]), 1e5)

    def test_facades(self):
        p = Pipeline(HOUSE)
        p.extractor.Update()
        facades = p.extractor.GetFacadeTable()
        self.assertGreaterEqual(facades.GetNumberOfRows(), 4)
        normals = column(facades, "Normal")
        # Walls: horizontal unit normals.
        np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-6)
        self.assertLess(np.abs(normals[:, 2]).max(), 1e-3)


    def test_session(self):
        # The session from Python: the reader it chose, the index, and a
        # building's façade rows and rig against the plain pipeline's tables.
        s = urbanlens.vtkCitySession()
        s.SetFileName(os.path.join(DATA_DIR, HOUSE))
        s.GetCameraRigSettings().SetMaximumSize(600)
        self.assertTrue(s.Open())
        self.assertEqual(s.GetReader().GetClassName(), "vtkCityGMLBuildingReader")
        self.assertEqual(s.GetNumberOfBuildings(), 1)
        self.assertEqual(s.FindBuilding(s.GetBuildingId(0)), 0)
        self.assertEqual(tuple(s.GetErrorMessages()), ())
        p = Pipeline(HOUSE)
        p.rig.Update()
        facades = p.extractor.GetFacadeTable()
        np.testing.assert_array_equal(column(s.GetBuildingFacades(0), "Normal"), column(facades, "Normal"))
        rig = s.GetCameraRig(0)
        self.assertIs(s.GetCameraRig(0), rig)
        self.assertEqual(rig.GetOutput().GetNumberOfRows(), p.rig.GetOutput().GetNumberOfRows())
        missing = urbanlens.vtkCitySession()
        missing.SetFileName(os.path.join(DATA_DIR, "no_such_file.gml"))
        self.assertFalse(missing.Open())
        self.assertIn("no_such_file.gml", missing.GetErrorMessages()[0])


class PanoramaGBuffers(unittest.TestCase):
    """Every covered pixel against its camera's ray and its façade plane."""

    @classmethod
    def setUpClass(cls):
        p = Pipeline(HOUSE)
        panorama = vtkMCOPPanorama()
        panorama.SetInputConnection(0, p.triangulator.GetOutputPort())
        panorama.SetCameraRigConnection(p.rig.GetOutputPort())
        panorama.Update()
        cls.pipeline, cls.panorama = p, panorama
        image = panorama.GetOutput()
        cls.width, cls.height, _ = image.GetDimensions()
        pd = image.GetPointData()

        def grid(name):
            a = numpy_support.vtk_to_numpy(pd.GetArray(name))
            # VTK images are x fastest: row j, column i.
            return a.reshape((cls.height, cls.width) + a.shape[1:])

        cls.position = grid("WorldPosition")
        cls.camera = grid("CameraId")
        cls.normal = grid("Normal")
        cls.depth = grid("Depth")
        cls.cameras = p.rig.GetOutput()
        cls.facades = p.extractor.GetFacadeTable()

    def test_size_is_the_rigs(self):
        size = numpy_support.vtk_to_numpy(self.cameras.GetFieldData().GetArray("PanoramaSize")).ravel()
        self.assertEqual((self.width, self.height), (size[0], size[1]))

    def test_background_is_nan(self):
        background = self.camera < 0
        self.assertTrue(background.any())
        self.assertTrue(np.isnan(self.position[background]).all())
        self.assertTrue(np.isnan(self.depth[background]).all())

    def test_pixels_lie_on_their_cameras_rays_and_facades(self):
        t = self.cameras
        pos, look, up = column(t, "Position"), column(t, "Direction"), column(t, "ViewUp")
        ww, wh = column(t, "WindowWidth"), column(t, "WindowHeight")
        x0, x1 = column(t, "ViewportX0"), column(t, "ViewportX1")
        y0, y1 = column(t, "ViewportY0"), column(t, "ViewportY1")
        row = column(t, "FacadeRow")
        centre, plane_normal = column(self.facades, "Centre"), column(self.facades, "Normal")
        jj, ii = np.mgrid[0 : self.height, 0 : self.width]
        covered_total = 0
        on_plane_total = 0
        for k in range(t.GetNumberOfRows()):
            mine = self.camera == k
            # A camera's pixels stay inside its viewport rectangle (its row of the layout).
            self.assertTrue((ii[mine] >= x0[k]).all() and (ii[mine] < x1[k]).all(), k)
            self.assertTrue((jj[mine] >= y0[k]).all() and (jj[mine] < y1[k]).all(), k)
            n = int(mine.sum())
            covered_total += n
            if n == 0:
                continue
            right = np.cross(look[k], up[k])
            # The pixel centre in the camera's window (orthographic camera).
            x = ((ii[mine] + 0.5 - x0[k]) / (x1[k] - x0[k]) - 0.5) * ww[k]
            y = ((jj[mine] + 0.5 - y0[k]) / (y1[k] - y0[k]) - 0.5) * wh[k]
            e = self.position[mine].astype(np.float64) - pos[k]
            # On the pixel's ray: the lateral coordinates are the pixel's.
            np.testing.assert_allclose(e @ right, x, rtol=0, atol=1e-3, err_msg=f"camera {k}")
            np.testing.assert_allclose(e @ up[k], y, rtol=0, atol=1e-3, err_msg=f"camera {k}")
            # Depth along the view direction.
            np.testing.assert_allclose(e @ look[k], self.depth[mine], rtol=0, atol=1e-3)
            # Normals face the camera.
            self.assertLessEqual(float((self.normal[mine] @ look[k]).max()), 1e-6)
            # Most of what a façade's camera sees is that façade's plane.
            off = (self.position[mine].astype(np.float64) - centre[row[k]]) @ plane_normal[row[k]]
            on_plane = int((np.abs(off) < 0.01).sum())
            self.assertGreater(on_plane, 0.5 * n, f"camera {k}: {on_plane} of {n} on its façade")
            on_plane_total += on_plane
        # Not an empty picture.
        self.assertGreater(covered_total, 0.3 * self.width * self.height)
        print(f"panorama {self.width}x{self.height}: {covered_total} covered pixels, "
              f"{on_plane_total} on their façade's plane")


class CityView(unittest.TestCase):
    """The styled city covers the pixels VTK's plain renderer covers."""

    def render_depth(self, renderer_setup, triangles):
        window = vtkRenderWindow()
        window.SetOffScreenRendering(True)
        window.SetSize(320, 240)
        renderer = vtkRenderer()
        renderer.SetBackground(1, 1, 1)
        window.AddRenderer(renderer)
        renderer_setup(renderer)
        camera = renderer.GetActiveCamera()
        camera.SetPosition(self.eye)
        camera.SetFocalPoint(self.centre)
        camera.SetViewUp(0, 0, 1)
        renderer.ResetCameraClippingRange(self.bounds)
        window.Render()
        z = vtkFloatArray()
        window.GetZbufferData(0, 0, 319, 239, z)
        depth = numpy_support.vtk_to_numpy(z).copy()
        window.Finalize()
        return depth.reshape(240, 320)

    def test_city_view_renders_the_buildings(self):
        p = Pipeline("berlin_open_data_sample_data.citygml")
        p.triangulator.Update()
        triangles = p.triangulator.GetOutput()
        self.bounds = triangles.GetBounds()
        b = self.bounds
        self.centre = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
        extent = max(b[1] - b[0], b[3] - b[2])
        self.eye = [self.centre[0] - extent, self.centre[1] - extent, self.centre[2] + extent]

        view = vtkCityView()
        view.SetInputConnection(p.triangulator.GetOutputPort())
        buildings = p.extractor
        buildings.Update()
        first = buildings.GetBuildingTable().GetValueByName(0, "BuildingId").ToString()
        view.GetWeights().AddFocusBuilding(first)
        styled = self.render_depth(view.Install, triangles)

        def plain(renderer):
            mapper = vtkPolyDataMapper()
            mapper.SetInputData(triangles)
            actor = vtkActor()
            actor.SetMapper(mapper)
            renderer.AddActor(actor)

        reference = self.render_depth(plain, triangles)
        covered, expected = styled < 1.0, reference < 1.0
        self.assertGreater(expected.sum(), 0.05 * expected.size, "the reference sees the city")

        def grow(mask):  # by one pixel, 4-connected
            out = mask.copy()
            out[1:] |= mask[:-1]
            out[:-1] |= mask[1:]
            out[:, 1:] |= mask[:, :-1]
            out[:, :-1] |= mask[:, 1:]
            return out

        # Silhouette pixels may go either way (crease lines, rasterization of
        # the pass's own draw); away from the silhouettes nothing may differ.
        silhouette = grow(expected) & grow(~expected)
        differ = covered != expected
        inside = int((differ & ~silhouette).sum())
        print(f"city view: {covered.sum()} pixels covered, VTK's renderer {expected.sum()}; "
              f"{differ.sum()} differ, {inside} of them off the silhouettes")
        self.assertLess(inside, 0.001 * expected.sum())
        self.assertLess(int(differ.sum()), 0.03 * expected.sum())


if __name__ == "__main__":
    DATA_DIR = sys.argv.pop(1)
    unittest.main(verbosity=2)
