# SPDX-License-Identifier: BSD-3-Clause
"""The UrbanLens plugin's filters in Debian 12's ParaView 5.11 (issue 25).

  pvpython TestFilters.py DIR     (run by scripts/paraview.sh)

DIR holds what ./build/bin/urbanlens (this system's CLI, VTK 9.1) wrote for
the same models (paraview.sh's write_filter_references): panoramas as .vti,
a solar run's rasters with its index.json and --json summary, `info --json
--facades`, `city --json` reports. Each filter of the plugin runs here on
the Data/ file the CLI read, and must give what the CLI gave:

- UrbanLens Panorama: `Color` equal bit for bit to `urbanlens panorama -o
  X.vti`'s, `CameraId` equal, WorldPosition/Normal/Depth to float
  tolerance, same extent, origin and spacing; for the defaults and for
  non-default layout, style, size and generalization;
- UrbanLens Solar Exposure: per façade the mean the CLI's index.json
  reports, and rasters equal to the CLI's EXR rasters;
- UrbanLens Facade Rasters: the CLI's index.json read onto the façades, one
  image per index entry, values equal to the solar filter's;
- UrbanLens Facades: façades per building and their widths as `info --json
  --facades` lists them;
- UrbanLens Focus Style Weights: the zone counts of `urbanlens city --json`
  for the rank metric, those of Eq. 2 on the partitions' bounds for the
  ground metric, the three proportions summing to 1 at every point; a
  focus point (FocusPoints) at the focus building's box centre gives the
  weights of that building by id, Phong within d0 and lines beyond d2 of it.

Ends with the line 'N passed, N failed'; exits 1 on any failure.
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

PROJECT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(PROJECT, "Data")
SINGLE = os.path.join(DATA, "CityGML_v2.gml")
BERLIN = os.path.join(DATA, "berlin_open_data_sample_data.citygml")
FOCUS = "BLDG_0003000e002837ee"

checks = Checks()
expect = checks.expect


def output(proxy, port=0):
    proxy.UpdatePipeline()
    return proxy.GetClientSideObject().GetOutputDataObject(port)


def array(data, name, kind="point"):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    fields = {"point": data.GetPointData(), "cell": data.GetCellData(), "field": data.GetFieldData()}[kind]
    a = fields.GetArray(name)
    return None if a is None else vtk_to_numpy(a)


def read_vti(path):
    from vtkmodules.vtkIOXML import vtkXMLImageDataReader

    reader = vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def images(collection):
    """The images of a partitioned dataset collection, in order, with their names."""
    from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet

    out = []
    for p in range(collection.GetNumberOfPartitionedDataSets()):
        name = collection.GetMetaData(p).Get(vtkCompositeDataSet.NAME()) if collection.HasMetaData(p) else ""
        for k in range(collection.GetNumberOfPartitions(p)):
            out.append((name, collection.GetPartition(p, k)))
    return out


def check_panorama(simple, reader, reference, label, **settings):
    import numpy

    want = read_vti(reference)
    panorama = simple.UrbanLensPanorama(Input=reader, **settings)
    got = output(panorama)
    expect(got.GetDimensions() == want.GetDimensions(), "%s: dimensions %s, the CLI's %s" % (label, got.GetDimensions(), want.GetDimensions()))
    expect(numpy.allclose(got.GetOrigin(), want.GetOrigin()) and numpy.allclose(got.GetSpacing(), want.GetSpacing()),
           "%s: origin %s spacing %s, the CLI's %s %s" % (label, got.GetOrigin(), got.GetSpacing(), want.GetOrigin(), want.GetSpacing()))
    color, wanted = array(got, "Color"), array(want, "Color")
    same = color is not None and wanted is not None and color.shape == wanted.shape and bool((color == wanted).all())
    differing = -1 if color is None or wanted is None or color.shape != wanted.shape else int((color != wanted).any(axis=1).sum())
    expect(same, "%s: Color equals the CLI's bit for bit (%d pixels differ)" % (label, differing))
    # A blank picture would pass a careless comparison: the building fills it.
    cameras = array(want, "CameraId")
    covered = 0.0 if cameras is None else float((cameras >= 0).mean())
    expect(covered > 0.3, "%s: the CLI's panorama shows the building (%.0f %% of the pixels)" % (label, 100 * covered))
    for name in ("CameraId", "WorldPosition", "Normal", "Depth"):
        g, w = array(got, name), array(want, name)
        if g is None or w is None or g.shape != w.shape:
            expect(False, "%s: %s %s, the CLI's %s" % (label, name, None if g is None else g.shape, None if w is None else w.shape))
            continue
        if name == "CameraId":
            expect(bool((g == w).all()), "%s: CameraId equals the CLI's" % label)
        else:
            # NaN (background) where the CLI has NaN, the rest to float tolerance.
            expect(bool((numpy.isnan(g) == numpy.isnan(w)).all()) and numpy.allclose(g[~numpy.isnan(g)], w[~numpy.isnan(w)], rtol=1e-5, atol=1e-4),
                   "%s: %s equals the CLI's to float tolerance" % (label, name))
    simple.Delete(panorama)


def main(folder):
    from paraview import simple

    plugin = os.environ.get("URBANLENS_PARAVIEW_PLUGIN", "")
    expect(os.path.isfile(plugin), "URBANLENS_PARAVIEW_PLUGIN names the built plugin ('%s')" % plugin)
    if not os.path.isfile(plugin):
        checks.report()
        return 1
    simple.LoadPlugin(plugin, remote=False)
    import numpy
    from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet

    single = simple.UrbanLensCityGMLreader(FileName=SINGLE)
    berlin = simple.UrbanLensCityGMLreader(FileName=BERLIN)

    # The panorama, as `urbanlens panorama -o X.vti` makes it.
    check_panorama(simple, single, os.path.join(folder, "panorama_default.vti"), "panorama (defaults, 400 px)", MaximumSize=400)
    check_panorama(simple, single, os.path.join(folder, "panorama_strip_edges.vti"), "panorama (strip, edges, generalized, 300 px)",
                   MaximumSize=300, Layout="Strip", Style="Edges", Generalize=0.5)
    # Off, the G-buffers are left out, Color stays.
    bare = simple.UrbanLensPanorama(Input=single, MaximumSize=400, GBuffers=0)
    image = output(bare)
    expect(image.GetPointData().GetArray("Color") is not None and image.GetPointData().GetArray("Depth") is None,
           "panorama without G-buffers: Color, no Depth")
    simple.Delete(bare)

    # Solar exposure against the CLI's run (index.json, EXR rasters).
    with open(os.path.join(folder, "solar", "index.json")) as f:
        index = json.load(f)
    solar = simple.UrbanLensSolarExposure(Input=single, TimeStepMinutes=120)
    computed = images(output(solar))
    expect(len(computed) == len(index["rasters"]), "solar: %d façade images, the CLI wrote %d rasters" % (len(computed), len(index["rasters"])))
    for (name, image), entry in zip(computed, index["rasters"]):
        mean = image.GetFieldData().GetArray("MeanIrradiation").GetValue(0)
        expect(name == "%s_facade%d" % (entry["building"], entry["facade"]), "solar: image '%s' for %s façade %d" % (name, entry["building"], entry["facade"]))
        expect(math.isclose(mean, entry["mean_kwh_m2"], rel_tol=1e-6), "solar %s: mean %.6f kWh/m², the CLI's %.6f" % (name, mean, entry["mean_kwh_m2"]))
    # The CLI's rasters read back through the raster index filter.
    rasters = simple.UrbanLensFacadeRasters(Input=single, FileName=os.path.join(folder, "solar", "index.json"))
    read = images(output(rasters))
    expect(len(read) == len(index["rasters"]), "rasters: %d images from index.json's %d entries" % (len(read), len(index["rasters"])))
    for (name, image), (solar_name, solar_image) in zip(read, computed):
        value, mine = array(image, "Value", "cell"), array(solar_image, "NormalisedIrradiation", "cell")
        expect(name == solar_name and image.GetDimensions() == solar_image.GetDimensions(), "rasters %s: on façade %s as the solar image" % (name, solar_name))
        expect(value is not None and mine is not None and value.shape == mine.shape and numpy.allclose(value, mine, rtol=1e-6, atol=1e-7),
               "rasters %s: the CLI's values equal the solar filter's" % name)
    simple.Delete(rasters)
    simple.Delete(solar)

    # Façades per building, as `info --json --facades` lists them.
    with open(os.path.join(folder, "berlin.info.json")) as f:
        info = json.load(f)
    facades = simple.UrbanLensFacades(Input=berlin)
    table = output(facades, 1)
    ids = table.GetColumnByName("BuildingId")
    widths = array_column(table, "Width")
    per_building = {}
    for row in range(table.GetNumberOfRows()):
        per_building.setdefault(ids.GetValue(row), []).append(widths[row])
    want = {b["id"]: [f["width"] for f in b.get("facade_table", [])] for b in info["buildings"]}
    expect(sum(len(w) for w in want.values()) > 50, "facades: the CLI lists the façades (%d)" % sum(len(w) for w in want.values()))
    expect({k: len(v) for k, v in per_building.items() if v} == {k: len(v) for k, v in want.items() if v}, "facades: façades per building as `info --facades`")
    expect(all(numpy.allclose(per_building.get(k, []), v) for k, v in want.items() if v), "facades: widths as `info --facades`")
    polygons = output(facades, 0)
    expect(polygons.GetNumberOfCells() > 0 and polygons.GetCellData().GetArray("FacadeId") is not None, "facades: port 0 has façade polygons with FacadeId")
    simple.Delete(facades)

    # Focus style weights, as the city view weighs them. The rank metric
    # against `urbanlens city --json`; the ground metric against the zones
    # of Eq. 2 worked out here from the partitions' bounds (the CLI's city
    # on VTK 9.1 counts other zones for this file: see the report).
    partitions = output(berlin)
    names = [partitions.GetMetaData(b).Get(vtkCompositeDataSet.NAME()) for b in range(partitions.GetNumberOfPartitionedDataSets())]
    bounds = [partitions.GetPartition(b, 0).GetBounds() for b in range(len(names))]
    focus = bounds[names.index(FOCUS)]
    centre = [(focus[0] + focus[1]) / 2, (focus[2] + focus[3]) / 2]
    ground = []
    for box in bounds:
        dx = max(box[0] - centre[0], 0.0, centre[0] - box[1])
        dy = max(box[2] - centre[1], 0.0, centre[1] - box[3])
        ground.append(math.hypot(dx, dy))
    # The largest of Eq. 2's weights for zones 30, 90, 200 m: Phong below
    # 60 m, lines beyond 145 m.
    own = [sum(d < 60 for d in ground), sum(60 <= d <= 145 for d in ground), sum(d > 145 for d in ground)]
    with open(os.path.join(folder, "city_rank.json")) as f:
        rank = json.load(f)["zone_buildings"]
    for want, settings in ((own, {}), ([rank["pr"], rank["npr"], rank["line"]], {"Metric": "Building rank", "RankZones": [2, 5, 10]})):
        weights = simple.UrbanLensFocusStyleWeights(Input=berlin, FocusBuildings=[FOCUS], **settings)
        data = output(weights)
        counts = array(data, "ZoneBuildingCounts", "field")
        expect(counts is not None and list(counts) == want, "style weights %s: zones %s, expected %s" % (settings, None if counts is None else list(counts), want))
        parts = [array(data, n) for n in ("PhongWeight", "GoochWeight", "LineWeight")]
        expect(all(p is not None and len(p) == data.GetNumberOfPoints() > 0 for p in parts), "style weights %s: three point arrays" % settings)
        if all(p is not None for p in parts):
            expect(numpy.allclose(parts[0] + parts[1] + parts[2], 1.0, atol=1e-5), "style weights %s: proportions sum to 1" % settings)
            expect(min(p.max() for p in parts) > 0.5, "style weights %s: every style dominates somewhere" % settings)
        simple.Delete(weights)

    # FocusPoints: a free point at the focus building's centre (its 3D box's,
    # from the partition's bounds here) weighs as the building by id, point
    # for point; the ground zones around it follow from the points' own
    # distances; a point elsewhere changes the weights.
    box_centre = [(focus[0] + focus[1]) / 2, (focus[2] + focus[3]) / 2, (focus[4] + focus[5]) / 2]
    for metric in ("3D Euclidean", "Ground 2D"):
        by_id = simple.UrbanLensFocusStyleWeights(Input=berlin, FocusBuildings=[FOCUS], Metric=metric)
        by_point = simple.UrbanLensFocusStyleWeights(Input=berlin, FocusPoints=box_centre, Metric=metric)
        a, b = array(output(by_id), "StyleWeights"), array(output(by_point), "StyleWeights")
        expect(a is not None and b is not None and a.shape == b.shape and numpy.allclose(a, b, atol=1e-6),
               "style weights %s: FocusPoints at the focus building's centre as FocusBuildings" % metric)
        if metric == "Ground 2D" and b is not None:
            points = output(by_point).GetPoints()
            d = numpy.array([math.hypot(*(numpy.array(points.GetPoint(p)[:2]) - box_centre[:2])) for p in range(points.GetNumberOfPoints())])
            expect((d < 29.9).any() and numpy.allclose(b[d < 29.9, 0], 1.0), "style weights: Phong within d0 = 30 m of the focus point")
            expect((d > 200.1).any() and numpy.allclose(b[d > 200.1, 2], 1.0), "style weights: lines beyond d2 = 200 m of the focus point")
        simple.Delete(by_id)
        simple.Delete(by_point)
    moved = simple.UrbanLensFocusStyleWeights(Input=berlin, FocusPoints=[box_centre[0] + 150, box_centre[1], box_centre[2]])
    c = array(output(moved), "StyleWeights")
    expect(c is not None and b is not None and not numpy.allclose(c, b, atol=1e-3), "style weights: a focus point 150 m away gives other weights")
    simple.Delete(moved)

    return checks.report()


def array_column(table, name):
    from vtkmodules.util.numpy_support import vtk_to_numpy

    return vtk_to_numpy(table.GetColumnByName(name))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: TestFilters.py DIR", file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
