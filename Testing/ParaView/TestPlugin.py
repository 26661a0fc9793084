# SPDX-License-Identifier: BSD-3-Clause
"""The UrbanLens ParaView plugin in Debian 12's ParaView 5.11 (issue 25).

  pvpython TestPlugin.py DIR     (run by scripts/paraview.sh)

DIR is the folder TestExports.py checked: models.txt names each model file,
manifest.json lists what VTK 9.1 reads back from the CLI's .vtp export of it.
The plugin (URBANLENS_PARAVIEW_PLUGIN) must load, and each model file opened
as File > Open does (OpenDataFile, by extension) must come through the
plugin's reader as one partition per building with the names, cells,
points and arrays of the CLI's .vtpc export, the buildings of `urbanlens
info --json`, the polygons `urbanlens export` reported, the georeference
as field data; Extract Block must give one building by its name; two
pieces (as two pvserver ranks ask) must hold disjoint buildings whose
union is the file. The reader is compiled from the same sources against ParaView's
VTK 9.2; the CLI against VTK 9.1.

Ends with the line 'N passed, N failed'; exits 1 on any failure.
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402
from TestExports import describe  # noqa: E402


def main(folder):
    from paraview import simple

    checks = Checks()
    expect = checks.expect

    plugin = os.environ.get("URBANLENS_PARAVIEW_PLUGIN", "")
    expect(os.path.isfile(plugin), "URBANLENS_PARAVIEW_PLUGIN names the built plugin ('%s')" % plugin)
    if not os.path.isfile(plugin):
        checks.report()
        return 1
    import paraview
    from paraview import servermanager
    from vtkmodules.vtkCommonDataModel import vtkDataAssembly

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
        data = source.GetClientSideObject().GetOutputDataObject(0)
        got = describe(data)
        # One partition per building, as the CLI's .vtpc export has them.
        vtpc = manifest[stem + "_vtpc.vtpc"]
        expect(data.IsA("vtkPartitionedDataSetCollection"), "%s: the reader gives a vtkPartitionedDataSetCollection (%s)" % (path, data.GetClassName()))
        expect([p["name"] for p in got] == [p["name"] for p in vtpc], "%s: partitions named %s" % (path, [p["name"] for p in got][:3]))
        expect([p["cells"] for p in got] == [p["cells"] for p in vtpc], "%s: cells per partition as in the CLI's .vtpc" % path)
        expect([p["points"] for p in got] == [p["points"] for p in vtpc], "%s: points per partition as in the CLI's .vtpc" % path)
        expect(all(g["arrays"] == e["arrays"] for g, e in zip(got, vtpc)), "%s: every partition's arrays as in the CLI's .vtpc" % path)
        expected = manifest[stem + "_vtp.vtp"][0]
        expect(sum(g["cells"] for g in got) == expected["cells"], "%s: %d polygons in all, the CLI's export has %d" % (path, sum(g["cells"] for g in got), expected["cells"]))
        # The georeference on the collection itself, as on the CLI's polydata.
        fields = {"field/" + data.GetFieldData().GetAbstractArray(a).GetName(): [data.GetFieldData().GetAbstractArray(a).GetNumberOfTuples(), data.GetFieldData().GetAbstractArray(a).GetNumberOfComponents()]
                  for a in range(data.GetFieldData().GetNumberOfArrays())}
        for name in ("field/SrsName", "field/Origin", "field/OriginLatLonHeight", "field/BuildingIds"):
            expect(name in expected["arrays"] and fields.get(name) == expected["arrays"][name], "%s: collection field array %s %s, expected %s" % (path, name, fields.get(name), expected["arrays"].get(name)))
        with open(os.path.join(folder, stem + "_vtp.info.json")) as i:
            buildings = [b["id"] for b in json.load(i)["buildings"]]
        with open(os.path.join(folder, stem + "_vtp.export.txt")) as s:
            polygons = int(s.read().split()[0])
        expect([g["name"] for g in got] == buildings, "%s: partitions are `info`'s %d buildings" % (path, len(buildings)))
        expect(sum(g["cells"] for g in got) == polygons, "%s: `export` wrote %d polygons" % (path, polygons))
        # Extract Block by building, through the reader's data assembly.
        pick = len(got) // 2
        node = vtkDataAssembly.MakeValidNodeName(got[pick]["name"])
        block = simple.ExtractBlock(Input=source, Assembly="Assembly", Selectors=["/City/" + node])
        block.UpdatePipeline()
        one = describe(block.GetClientSideObject().GetOutputDataObject(0))
        expect(len(one) == 1 and one[0]["cells"] == got[pick]["cells"] and one[0]["cells"] > 0,
               "%s: Extract Block /City/%s gives that building's %d cells (%s)" % (path, node, got[pick]["cells"], [o["cells"] for o in one]))
        simple.Delete(block)
        # Pieces (pvserver ranks): disjoint building sets whose union is the file.
        reader = source.GetClientSideObject()
        held = []
        for piece in range(2):
            reader.UpdatePiece(piece, 2, 0)
            pieces = reader.GetOutputDataObject(0)
            held.append({p["name"] for p in describe(pieces) if p["cells"] > 0})
            expect(pieces.GetNumberOfPartitionedDataSets() == len(got), "%s: piece %d of 2 keeps all %d buildings' partitioned datasets (empty or not)" % (path, piece, len(got)))
        everything = {g["name"] for g in got if g["cells"] > 0}
        expect(not (held[0] & held[1]) and held[0] | held[1] == everything and (len(everything) < 2 or (held[0] and held[1])),
               "%s: two pieces hold disjoint buildings (%d, %d) whose union is the file's %d" % (path, len(held[0]), len(held[1]), len(everything)))
        reader.UpdatePiece(0, 1, 0)
        simple.Delete(source)
        # The partition filter, kept for the module readers' polydata: the
        # CLI's .vtp export split equals its .vtpc export.
        vtp = simple.OpenDataFile(os.path.join(folder, stem + "_vtp.vtp"))
        partitions = simple.UrbanLensBuildingsAsPartitions(Input=vtp)
        partitions.UpdatePipeline()
        split = describe(partitions.GetClientSideObject().GetOutputDataObject(0))
        expect([(p["name"], p["cells"]) for p in split] == [(p["name"], p["cells"]) for p in vtpc], "%s: Buildings As Partitions on the .vtp export gives the .vtpc's partitions" % path)
        simple.Delete(partitions)
        simple.Delete(vtp)
    return checks.report()


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: TestPlugin.py DIR", file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
