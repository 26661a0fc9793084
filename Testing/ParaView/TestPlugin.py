# SPDX-License-Identifier: BSD-3-Clause
"""The UrbanLens ParaView plugin in Debian 12's ParaView 5.11 (issue 25).

  pvpython TestPlugin.py DIR     (run by scripts/paraview.sh)

DIR is the folder TestExports.py checked: models.txt names each model file,
manifest.json lists what VTK 9.1 reads back from the CLI's .vtp export of it.
The plugin (URBANLENS_PARAVIEW_PLUGIN) must load, and each model file opened
as File > Open does (OpenDataFile, by extension) must come through the
plugin's reader with the same cells, points and arrays as the CLI's export,
the buildings of `urbanlens info --json`, the polygons `urbanlens export`
reported. The reader is compiled from the same sources against ParaView's
VTK 9.2; the CLI against VTK 9.1.

Ends with the line 'N passed, N failed'; exits 1 on any failure.
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from TestExports import describe  # noqa: E402


def main(folder):
    from paraview import simple

    passed = failed = 0

    def expect(condition, what):
        nonlocal passed, failed
        if condition:
            passed += 1
        else:
            failed += 1
            print("FAIL: " + what)

    plugin = os.environ.get("URBANLENS_PARAVIEW_PLUGIN", "")
    expect(os.path.isfile(plugin), "URBANLENS_PARAVIEW_PLUGIN names the built plugin ('%s')" % plugin)
    if not os.path.isfile(plugin):
        print("%d passed, %d failed" % (passed, failed))
        return 1
    import paraview
    from paraview import servermanager

    simple.LoadPlugin(plugin, remote=False)
    definitions = servermanager.ProxyManager().SMProxyManager.GetProxyDefinitionManager()
    for name in ("CityGMLBuildingReader", "CityJSONBuildingReader"):
        expect(definitions.HasDefinition("sources", name), "the plugin defines the reader " + name)

    factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
    with open(os.path.join(folder, "manifest.json")) as f:
        manifest = json.load(f)
    with open(os.path.join(folder, "models.txt")) as f:
        models = [line.rstrip("\n").split("\t") for line in f if line.strip()]
    expect(len(models) >= 3, "models.txt lists the models (%d)" % len(models))
    for stem, path in models:
        want = "CityJSONBuildingReader" if path.endswith(".json") else "CityGMLBuildingReader"
        # What File > Open offers for the file: ParaView asks which reader
        # where several match (its own CityGML reader claims .gml too).
        offered = factory.GetReaders(path, servermanager.ActiveConnection.Session)
        names = [offered.GetString(k) for k in range(1, offered.GetLength(), 3)]
        expect(want in names, "%s: File > Open offers %s, expected %s among them" % (path, names, want))
        try:
            source = simple.OpenDataFile(path)
        except RuntimeError as error:  # no reader for the file
            print(error)
            source = None
        expect(source is not None, path + ": OpenDataFile found a reader")
        if source is None:
            continue
        if source.SMProxy.GetXMLName() != want:
            # OpenDataFile takes the first reader offered: where that is
            # another one, the choice a user makes in File > Open's dialog
            # (created as OpenDataFile creates its reader).
            simple.Delete(source)
            label = servermanager.ProxyManager().GetPrototypeProxy("sources", want).GetXMLLabel()
            source = getattr(servermanager.sources, paraview.make_name_valid(label))(FileName=path)
        expect(source.SMProxy.GetXMLName() == want, "%s: read by %s" % (path, source.SMProxy.GetXMLName()))
        source.UpdatePipeline()
        got = describe(source.GetClientSideObject().GetOutputDataObject(0))
        # The buildings as partitions, as the CLI's .vtpc export has them.
        partitions = simple.UrbanLensBuildingsAsPartitions(Input=source)
        partitions.UpdatePipeline()
        split = describe(partitions.GetClientSideObject().GetOutputDataObject(0))
        vtpc = manifest[stem + "_vtpc.vtpc"]
        expect([p["name"] for p in split] == [p["name"] for p in vtpc], "%s: partitions named %s" % (path, [p["name"] for p in split][:3]))
        expect([p["cells"] for p in split] == [p["cells"] for p in vtpc], "%s: cells per partition as in the CLI's .vtpc" % path)
        expect(split and split[0]["arrays"] == vtpc[0]["arrays"], "%s: the first partition's arrays as in the CLI's .vtpc" % path)
        simple.Delete(partitions)
        simple.Delete(source)
        expected = manifest[stem + "_vtp.vtp"]
        expect(len(got) == 1, "%s: one polydata" % path)
        if len(got) != 1:
            continue
        g, e = got[0], expected[0]
        expect(g["cells"] == e["cells"], "%s: %d polygons, the CLI's export has %d" % (path, g["cells"], e["cells"]))
        expect(g["points"] == e["points"], "%s: %d points, the CLI's export has %d" % (path, g["points"], e["points"]))
        expect(set(g["arrays"]) == set(e["arrays"]), "%s: arrays %s" % (path, sorted(set(g["arrays"]) ^ set(e["arrays"]))))
        for name, shape in e["arrays"].items():
            expect(g["arrays"].get(name) == shape, "%s: array %s %s, expected %s" % (path, name, g["arrays"].get(name), shape))
        with open(os.path.join(folder, stem + "_vtp.info.json")) as i:
            buildings = len(json.load(i)["buildings"])
        with open(os.path.join(folder, stem + "_vtp.export.txt")) as s:
            polygons = int(s.read().split()[0])
        expect(g["arrays"].get("field/BuildingIds", [0])[0] == buildings, "%s: BuildingIds %s, `info` lists %d buildings" % (path, g["arrays"].get("field/BuildingIds"), buildings))
        expect(g["cells"] == polygons, "%s: %d polygons, `export` wrote %d" % (path, g["cells"], polygons))
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: TestPlugin.py DIR", file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
