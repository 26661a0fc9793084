# SPDX-License-Identifier: BSD-3-Clause
"""ParaView's render view of the plugin reader's output, coloured by SurfaceType (issue 25).

  pvpython TestRenderSurfaceTypes.py OUT.png [--write-baseline]   (run by scripts/paraview.sh)

Opens Data/berlin_open_data_sample_data.citygml with the plugin's CityGML
reader, shows it in a 640x480 render view from a fixed camera, coloured by
the cell array SurfaceType through a categorical table (walls grey, roofs
red, grounds brown, closures blue, ...), saves the picture to OUT.png and
compares it with Testing/ParaView/Baseline/SurfaceTypes.png (vtkImageDifference,
which allows a pixel of shift; thresholded error at most 20, VTK's
regression tests use 10 for their own rendering). --write-baseline writes the
baseline instead (look at it before committing it).

Ends with the line 'N passed, N failed'; exits 1 on any failure.
"""
import os
import shutil
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
PROJECT = os.path.dirname(os.path.dirname(HERE))
MODEL = os.path.join(PROJECT, "Data", "berlin_open_data_sample_data.citygml")
BASELINE = os.path.join(HERE, "Baseline", "SurfaceTypes.png")
# vtkCityGMLBuildingReader::SurfaceTypes: Other, Wall, Roof, Ground, Closure,
# OuterCeiling, OuterFloor, Window, Door.
COLOURS = [
    (0, "Other", (0.6, 0.2, 0.8)),
    (1, "Wall", (0.85, 0.85, 0.82)),
    (2, "Roof", (0.8, 0.15, 0.1)),
    (3, "Ground", (0.45, 0.3, 0.15)),
    (4, "Closure", (0.2, 0.4, 0.9)),
    (5, "OuterCeiling", (0.1, 0.7, 0.3)),
    (6, "OuterFloor", (0.9, 0.7, 0.1)),
    (7, "Window", (0.3, 0.8, 0.9)),
    (8, "Door", (0.5, 0.3, 0.1)),
]


def render(simple, picture):
    """The reader's output in a 640x480 render view coloured by SurfaceType, saved to picture."""
    reader = simple.UrbanLensCityGMLreader(FileName=MODEL)
    view = simple.CreateRenderView()
    view.ViewSize = [640, 480]
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    # ParaView 5.11 draws the background from a palette unless told not to.
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    display = simple.Show(reader, view)
    simple.ColorBy(display, ("CELLS", "SurfaceType"))
    lut = simple.GetColorTransferFunction("SurfaceType")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = [str(v) for entry in COLOURS for v in (entry[0], entry[1])]
    lut.IndexedColors = [c for entry in COLOURS for c in entry[2]]
    display.SetScalarBarVisibility(view, False)
    # A fixed oblique camera from the south-west, above the roofs (not reset
    # to the data by the first render, as simple.Render would).
    simple._DisableFirstRenderCameraReset()
    view.CameraFocalPoint = [15.0, -15.0, 5.0]
    view.CameraPosition = [-330.0, -495.0, 415.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    simple.Render(view)
    simple.SaveScreenshot(picture, view, ImageResolution=[640, 480])


def difference(picture, baseline=BASELINE):
    """vtkImageDifference's thresholded error of picture against baseline (None: sizes differ)."""
    from vtkmodules.vtkImagingCore import vtkImageDifference
    from vtkmodules.vtkIOImage import vtkPNGReader

    images = []
    for path in (picture, baseline):
        png = vtkPNGReader()
        png.SetFileName(path)
        png.Update()
        images.append(png.GetOutput())
    if images[0].GetDimensions() != images[1].GetDimensions():
        return None
    diff = vtkImageDifference()
    diff.SetInputData(images[0])
    diff.SetImageData(images[1])
    diff.Update()
    return diff.GetThresholdedError()


def main(picture, write_baseline):
    from paraview import simple

    checks = Checks()
    expect = checks.expect

    simple.LoadPlugin(os.environ.get("URBANLENS_PARAVIEW_PLUGIN", ""), remote=False)
    render(simple, picture)
    expect(os.path.isfile(picture), "the render view saved " + picture)
    if write_baseline:
        os.makedirs(os.path.dirname(BASELINE), exist_ok=True)
        shutil.copyfile(picture, BASELINE)
        print("baseline written: " + BASELINE)
    error = difference(picture)
    expect(error is not None and error <= 20.0, "thresholded error %s against %s (at most 20, same size)" % (error, BASELINE))
    return checks.report()


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3) or (len(sys.argv) == 3 and sys.argv[2] != "--write-baseline"):
        print("usage: TestRenderSurfaceTypes.py OUT.png [--write-baseline]", file=sys.stderr)
        sys.exit(2)
    code = main(sys.argv[1], len(sys.argv) == 3)
    # Without ParaView's teardown: under Xvfb its render view's GLX context
    # is gone by then and the X error (GLXBadContext) would end pvpython
    # with status 1 after the test is done.
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
