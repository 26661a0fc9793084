# SPDX-License-Identifier: BSD-3-Clause
"""UrbanLens' exports opened by Debian 12's ParaView 5.11 (issue 25).

Two halves, run by scripts/paraview.sh:

  python3 TestExports.py --manifest DIR   (this system's VTK 9.1)
      lists every file of DIR (written by ./build/bin/urbanlens, see
      paraview.sh) as VTK 9.1 reads it: per leaf dataset its name, cells,
      points and arrays (name, tuples, components) -> DIR/manifest.json.
      TestExportCommand proves that VTK 9.1's read-back is the model itself.
  pvpython TestExports.py --check DIR     (ParaView's root)
      opens every file with paraview.simple.OpenDataFile, as File > Open
      does, and requires the same leaves, cells, points and arrays; and, for
      the model exports, the buildings and polygons that `urbanlens info
      --json` and `urbanlens export` reported; every .glb through
      ParaView's glTF reader: one block per building, the triangles
      `export` reported, per-vertex colours on the city view's.

Ends with the line 'N passed, N failed'; exits 1 on any failure.
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402


def leaves(data):
    """(name, leaf dataset) for every non-composite leaf, in order."""
    from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet, vtkDataObjectTree, vtkPartitionedDataSetCollection

    if isinstance(data, vtkPartitionedDataSetCollection):
        # Names are on the partitioned datasets, one per building.
        out = []
        for p in range(data.GetNumberOfPartitionedDataSets()):
            name = ""
            if data.HasMetaData(p) and data.GetMetaData(p).Has(vtkCompositeDataSet.NAME()):
                name = data.GetMetaData(p).Get(vtkCompositeDataSet.NAME())
            for k in range(data.GetNumberOfPartitions(p)):
                out.append((name, data.GetPartition(p, k)))
        return out
    if not isinstance(data, vtkDataObjectTree):
        return [("", data)]
    out = []
    it = data.NewTreeIterator()
    it.VisitOnlyLeavesOn()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        name = ""
        info = it.GetCurrentMetaData() if it.HasCurrentMetaData() else None
        if info is not None and info.Has(vtkCompositeDataSet.NAME()):
            name = info.Get(vtkCompositeDataSet.NAME())
        out.append((name, it.GetCurrentDataObject()))
        it.GoToNextItem()
    return out


def describe(data):
    """The comparable content of a data object read from a file."""
    result = []
    for name, leaf in leaves(data):
        entry = {"name": name, "cells": leaf.GetNumberOfCells(), "points": leaf.GetNumberOfPoints(), "arrays": {}}
        for kind, fields in (("point", leaf.GetPointData()), ("cell", leaf.GetCellData()), ("field", leaf.GetFieldData())):
            for a in range(fields.GetNumberOfArrays()):
                array = fields.GetAbstractArray(a)
                entry["arrays"]["%s/%s" % (kind, array.GetName())] = [
                    array.GetNumberOfTuples(),
                    array.GetNumberOfComponents(),
                ]
        result.append(entry)
    return result


def export_files(folder):
    return sorted(f for f in os.listdir(folder) if os.path.splitext(f)[1] in (".vtp", ".vtm", ".vtpc", ".vti"))


def manifest(folder):
    from vtkmodules.vtkIOXML import (
        vtkXMLImageDataReader,
        vtkXMLMultiBlockDataReader,
        vtkXMLPartitionedDataSetCollectionReader,
        vtkXMLPolyDataReader,
    )

    readers = {
        ".vtp": vtkXMLPolyDataReader,
        ".vtm": vtkXMLMultiBlockDataReader,
        ".vtpc": vtkXMLPartitionedDataSetCollectionReader,
        ".vti": vtkXMLImageDataReader,
    }
    files = {}
    for f in export_files(folder):
        reader = readers[os.path.splitext(f)[1]]()
        reader.SetFileName(os.path.join(folder, f))
        reader.Update()
        files[f] = describe(reader.GetOutputDataObject(0))
    with open(os.path.join(folder, "manifest.json"), "w") as out:
        json.dump(files, out, indent=1)
    print("manifest: %d files" % len(files))


def check(folder):
    from paraview import simple

    with open(os.path.join(folder, "manifest.json")) as f:
        expected_files = json.load(f)
    checks = Checks()
    expect = checks.expect

    expect(len(expected_files) >= 4, "the manifest lists the exports (%d files)" % len(expected_files))
    for f, expected in sorted(expected_files.items()):
        path = os.path.join(folder, f)
        source = simple.OpenDataFile(path)
        expect(source is not None, f + ": OpenDataFile found a reader")
        if source is None:
            continue
        source.UpdatePipeline()
        # The builtin session's reader itself: Fetch's reduction cannot hold
        # a partitioned dataset collection.
        got = describe(source.GetClientSideObject().GetOutputDataObject(0))
        simple.Delete(source)
        expect(len(got) == len(expected), "%s: %d leaves, expected %d" % (f, len(got), len(expected)))
        for e, g in zip(expected, got):
            where = "%s leaf '%s'" % (f, e["name"])
            expect(g["name"] == e["name"], "%s: named '%s'" % (where, g["name"]))
            expect(g["cells"] == e["cells"], "%s: %d cells, expected %d" % (where, g["cells"], e["cells"]))
            expect(g["points"] == e["points"], "%s: %d points, expected %d" % (where, g["points"], e["points"]))
            for name, shape in e["arrays"].items():
                expect(g["arrays"].get(name) == shape, "%s: array %s %s, expected %s" % (where, name, g["arrays"].get(name), shape))
        # The CLI's own account of the model: buildings and their ids from
        # `info --json`, polygons from `export`'s summary line.
        stem = f.rsplit(".", 1)[0]
        info_path = os.path.join(folder, stem + ".info.json")
        summary_path = os.path.join(folder, stem + ".export.txt")
        if os.path.exists(info_path) and os.path.exists(summary_path):
            with open(info_path) as i:
                buildings = [b["id"] for b in json.load(i)["buildings"]]
            with open(summary_path) as s:
                polygons = int(s.read().split()[0])
            expect(sum(g["cells"] for g in got) == polygons, "%s: %d polygons in all, `export` wrote %d" % (f, sum(g["cells"] for g in got), polygons))
            if not f.endswith(".vtp"):
                names = [g["name"] for g in got]
                expect(names == buildings, "%s: blocks %s, `info` lists %d buildings" % (f, names[:3], len(buildings)))
    check_gltf(folder, expect)
    return checks.report()


def check_gltf(folder, expect):
    """Every .glb opens with ParaView's glTF reader: one block per building,
    the triangles `export` reported; the city view's (…_glbfocus) with
    per-vertex colours on every piece."""
    from paraview import simple
    from vtkmodules.vtkCommonDataModel import vtkDataObjectTree

    files = sorted(f for f in os.listdir(folder) if f.endswith(".glb"))
    expect(len(files) >= 4, "the glTF exports are there (%d files)" % len(files))
    for f in files:
        stem = f[: -len(".glb")]
        source = simple.OpenDataFile(os.path.join(folder, f))
        expect(source is not None and source.GetXMLName() == "glTF 2.0 Reader", f + ": OpenDataFile found ParaView's glTF reader")
        if source is None:
            continue
        source.UpdatePipeline()
        data = source.GetClientSideObject().GetOutputDataObject(0)
        pieces = [leaf for _, leaf in leaves(data)]
        blocks = data.GetNumberOfBlocks() if isinstance(data, vtkDataObjectTree) else 0
        simple.Delete(source)
        with open(os.path.join(folder, stem + ".info.json")) as i:
            buildings = len(json.load(i)["buildings"])
        with open(os.path.join(folder, stem + ".export.txt")) as s:
            triangles = int(s.read().split()[0])
        expect(blocks == buildings, "%s: %d blocks, `info` lists %d buildings" % (f, blocks, buildings))
        got = sum(p.GetNumberOfPolys() for p in pieces)
        expect(got == triangles, "%s: %d triangles, `export` wrote %d" % (f, got, triangles))
        if stem.endswith("_glbfocus"):
            coloured = [p for p in pieces if p.GetPointData().GetArray("COLOR_0") is not None or p.GetPointData().GetScalars() is not None]
            expect(len(pieces) > 0 and len(coloured) == len(pieces), "%s: per-vertex colours on %d of %d pieces" % (f, len(coloured), len(pieces)))


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--manifest":
        manifest(sys.argv[2])
        sys.exit(0)
    if len(sys.argv) == 3 and sys.argv[1] == "--check":
        sys.exit(check(sys.argv[2]))
    print("usage: TestExports.py --manifest DIR | --check DIR", file=sys.stderr)
    sys.exit(2)
