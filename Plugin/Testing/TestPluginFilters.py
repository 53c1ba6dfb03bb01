# SPDX-License-Identifier: BSD-3-Clause
"""pvpython/pvbatch test of the ParaView plugin: load it, read the blunt fin with ParaView's
PLOT3D reader, apply "Curvilinear To C-Space", "Texture Advection" (CPU and GPU) and
"C-Space Path Accuracy", and check their outputs (dimensions, ranges, no NaN).

    pvpython TestPluginFilters.py PLUGIN_FILE DATA_DIR

Exits 125 (skipped) when the data are missing.
"""
import math
import os
import sys

try:
    import plugin_test_display  # noqa: F401 (holds the X display: plugin_test_display.py)
except ImportError:
    pass  # (the GUI, through --script: Qt holds its display)

from paraview import servermanager
from paraview.simple import LoadPlugin, PLOT3DReader


def fail(why):
    print("FAIL:", why)
    sys.exit(1)


def array_range(proxy, name, association="POINTS"):
    info = proxy.GetDataInformation().DataInformation
    arrays = (info.GetPointDataInformation() if association == "POINTS"
              else info.GetCellDataInformation())
    a = arrays.GetArrayInformation(name)
    if a is None:
        fail(f"{proxy.GetXMLLabel()}: no array {name}")
    lo, hi = a.GetComponentRange(-1)
    if not (math.isfinite(lo) and math.isfinite(hi)):
        fail(f"{name}: non-finite range {lo} {hi}")
    return lo, hi


def leaves_of(data):
    """@p data, or the leaves of a composite data set in traversal order."""
    if not data.IsA("vtkCompositeDataSet"):
        return [data]
    it = data.NewIterator()
    it.InitTraversal()
    leaves = []
    while not it.IsDoneWithTraversal():
        leaves.append(it.GetCurrentDataObject())
        it.GoToNextItem()
    return leaves


def max_difference(a, b, name):
    """The largest |a - b| of the point array @p name over the leaves of two data objects."""
    pairs = list(zip(leaves_of(a), leaves_of(b)))
    if not pairs or len(leaves_of(a)) != len(leaves_of(b)):
        return math.inf
    diff = 0.0
    for x, y in pairs:
        u, v = x.GetPointData().GetArray(name), y.GetPointData().GetArray(name)
        if u is None or v is None or u.GetNumberOfTuples() != v.GetNumberOfTuples():
            return math.inf
        for t in range(u.GetNumberOfTuples()):
            diff = max(diff, abs(u.GetTuple1(t) - v.GetTuple1(t)))
    return diff


def backend_that_ran(data):
    """The "AdvectionBackend" field data of the first leaf of @p data that has it."""
    for leaf in leaves_of(data):
        a = leaf.GetFieldData().GetAbstractArray("AdvectionBackend")
        if a is not None:
            return a.GetValue(0)
    return "?"


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: TestPluginFilters.py PLUGIN_FILE DATA_DIR")
    plugin, data = sys.argv[1], sys.argv[2]
    xyz = os.path.join(data, "bluntfin", "bluntfinxyz.bin")
    q = os.path.join(data, "bluntfin", "bluntfinq.bin")
    if not (os.path.exists(xyz) and os.path.exists(q)):
        print("SKIP: no blunt fin in", data)
        sys.exit(125)
    LoadPlugin(plugin, remote=False, ns=globals())
    reader = PLOT3DReader(FileName=xyz, QFileName=[q], AutoDetectFormat=1)
    reader.Functions = [200]
    cspace = CurvilinearToCSpace(Input=reader)  # noqa: F821 (from the plugin)
    cspace.Vectors = ["POINTS", "Velocity"]
    cspace.SamplingFactor = 2.0
    cspace.UpdatePipeline()
    info = cspace.GetDataInformation()
    extent = info.DataInformation.GetExtent()
    dims = [extent[1] - extent[0] + 1, extent[3] - extent[2] + 1, extent[5] - extent[4] + 1]
    # Under MPI the reader gives each rank a piece (split along k) and each rank transforms
    # its own: the union of the pieces' textures is reported.
    ranks = servermanager.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    if ranks == 1 and dims != [79, 63, 63]:
        fail(f"C-Space texture dimensions {dims}, expected [79, 63, 63]")
    if ranks > 1 and not (dims[:2] == [79, 63] and 2 < dims[2] <= 63):
        fail(f"C-Space texture dimensions {dims} on {ranks} ranks")
    lo, hi = array_range(cspace, "CSpaceVelocity")  # (the magnitude's)
    if not (lo == 0.0 and 1.0 < hi < 10.0):  # no-slip walls; the fastest texels
        fail(f"CSpaceVelocity magnitude range {lo} {hi}")
    print(f"Curvilinear To C-Space: {dims} texels, |CSpaceVelocity| [{lo:.4g}, {hi:.4g}]")

    for backend in (0, 1):
        adv = TextureAdvection(Input=cspace)  # noqa: F821
        adv.Backend = backend
        adv.NumberOfSteps = 8
        adv.InitialTexture = "White noise"
        adv.UpdatePipeline()
        lo, hi = array_range(adv, "AdvectedTexture")
        if not (0.0 <= lo < 0.2 and 0.8 < hi <= 1.0):
            fail(f"AdvectedTexture range {lo} {hi} (backend {backend})")
        ran = backend_that_ran(servermanager.Fetch(adv))
        if backend == 0 and ran != "CPU":
            fail(f"Texture Advection asked for the CPU ran on {ran}")
        print(f"Texture Advection ({'GPU' if backend else 'CPU'} asked, {ran} ran): "
              f"AdvectedTexture [{lo:.3f}, {hi:.3f}]")

    # The seeding as its own filter on the advection's initial-texture input gives the
    # advection's own sparse noise, exactly.
    seeding = TextureSeeding(Input=cspace)  # noqa: F821
    seeding.Texture = "Sparse noise"
    fed = TextureAdvection(Input=cspace, InitialTextureInput=seeding)  # noqa: F821
    fed.InitialTexture = "Input texture"
    fed.Backend = 0
    fed.NumberOfSteps = 8
    own = TextureAdvection(Input=cspace)  # noqa: F821
    own.InitialTexture = "Sparse noise"
    own.Backend = 0
    own.NumberOfSteps = 8
    a, b = servermanager.Fetch(fed), servermanager.Fetch(own)
    diff = max_difference(a, b, "AdvectedTexture")
    if diff != 0.0:
        fail(f"Texture Seeding -> Texture Advection differs from the built-in noise by {diff}")
    print(f"Texture Seeding -> Texture Advection = the built-in sparse noise (max |diff| {diff})")

    acc = CSpacePathAccuracy(Input=reader)  # noqa: F821
    acc.Vectors = ["POINTS", "Velocity"]
    acc.NumberOfSeeds = 16
    acc.UpdatePipeline()
    lo, hi = array_range(acc, "CSpacePathDeviation", "CELLS")
    if not (lo == -1.0 and 0.0 < hi < 100.0):
        fail(f"CSpacePathDeviation range {lo} {hi}")
    print(f"C-Space Path Accuracy: CSpacePathDeviation [{lo:.3g}, {hi:.3g}] cells")
    print("PASS")


if __name__ == "__main__":
    main()
