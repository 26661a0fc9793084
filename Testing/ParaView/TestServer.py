# SPDX-License-Identifier: BSD-3-Clause
"""The city on `mpirun -n 2 pvserver`, with a pvpython client (issue 25).

  pvpython TestServer.py HOST PORT RANKS OUTDIR   (run by scripts/paraview.sh --server-test)

Connects to a pvserver of RANKS MPI ranks, loads the plugin on the server,
opens Data/berlin_open_data_sample_data.citygml with the plugin's reader
there, and asks which rank holds which building (the reader's partitions
merged, each rank's own output fetched to the client): the
ranks must hold disjoint, non-empty building sets whose union is every
building of the file, as the reader deals them (building b on rank
b % RANKS), with every polygon of the file among them; the server's
render view of them coloured by SurfaceType (composited from the ranks)
must match the one-process baseline of TestRenderSurfaceTypes.py.

Ends with the line 'N passed, N failed'; exits 1 on any failure.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402
import TestRenderSurfaceTypes  # noqa: E402

PROJECT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MODEL = os.path.join(PROJECT, "Data", "berlin_open_data_sample_data.citygml")


def main(host, port, ranks, out):
    from paraview import servermanager, simple
    from vtkmodules.util.numpy_support import vtk_to_numpy

    checks = Checks()
    expect = checks.expect

    # One process first: the file's polygons and buildings.
    plugin = os.environ["URBANLENS_PARAVIEW_PLUGIN"]
    simple.LoadPlugin(plugin, remote=False)
    local = simple.UrbanLensCityGMLreader(FileName=MODEL)
    local.UpdatePipeline()
    whole = local.GetClientSideObject().GetOutputDataObject(0)
    polygons = local.GetDataInformation().GetNumberOfCells()
    count = whole.GetNumberOfPartitionedDataSets()
    simple.Delete(local)

    # ParaView itself retries for a minute while the server starts.
    try:
        connection = simple.Connect(host, port)
    except RuntimeError:
        connection = None
    expect(connection is not None, "connected to the pvserver at %s:%d" % (host, port))
    if connection is None:
        checks.report()
        return 1
    expect(servermanager.ActiveConnection.GetNumberOfDataPartitions() == ranks,
           "the server has %d ranks, expected %d" % (servermanager.ActiveConnection.GetNumberOfDataPartitions(), ranks))
    simple.LoadPlugin(plugin, remote=True)
    reader = simple.UrbanLensCityGMLreader(FileName=MODEL)
    merged = simple.MergeBlocks(Input=reader)
    merged.UpdatePipeline()
    held, cells = [], 0
    for r in range(ranks):
        # That rank's own output only (Fetch with a process number).
        data = servermanager.Fetch(merged, r)
        index = data.GetCellData().GetArray("BuildingIndex") if data is not None else None
        held.append(set(int(b) for b in vtk_to_numpy(index)) if index is not None else set())
        cells += data.GetNumberOfCells() if data is not None else 0
    print("buildings per rank: %s of %d" % ([len(h) for h in held], count))
    expect(count == 61, "one process reads the file's 61 buildings (%d)" % count)
    expect(all(held), "every rank holds buildings (%s)" % [len(h) for h in held])
    expect(all(not (held[a] & held[b]) for a in range(ranks) for b in range(a + 1, ranks)), "the ranks' building sets are disjoint")
    expect(set().union(*held) == set(range(count)), "their union is every building of the file")
    expect(all(b % ranks == r for r in range(ranks) for b in held[r]), "building b is on rank b %% %d" % ranks)
    # Every polygon of the file, each on one rank: the one-process count.
    expect(cells == polygons, "the ranks hold %d polygons, one process reads %d" % (cells, polygons))
    # The two ranks' picture, composited by the server, is the one-process
    # picture (TestRenderSurfaceTypes' view and baseline).
    picture = os.path.join(out, "surface_types_pvserver.png")
    TestRenderSurfaceTypes.render(simple, picture)
    error = TestRenderSurfaceTypes.difference(picture)
    expect(error is not None and error <= 20.0, "the pvserver's picture against the one-process baseline: thresholded error %s (at most 20)" % error)
    return checks.report()


if __name__ == "__main__":
    if len(sys.argv) != 5:
        print("usage: TestServer.py HOST PORT RANKS OUTDIR", file=sys.stderr)
        sys.exit(2)
    code = main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4])
    # Without the teardown's X error (see TestRenderSurfaceTypes.py).
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
