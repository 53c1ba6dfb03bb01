"""The C++ checks of vtkCToCSpaceResample, from Python (Debian's python3-vtk9).

Affine exactness, second-order convergence on the cylinder, the singular axis, scale
invariance, bad input, and the real data sets (skipped when ../shared/data is absent).
Exits non-zero on the first failed check.
"""
import math
import os
import sys

import curviflow
from curviflow import vtkCToCSpaceResample, vtkCurvilinearFlowSource
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkStructuredGrid
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm

DOUBLE = vtkAlgorithm.DOUBLE_PRECISION


def check(cond, what):
    if not cond:
        print("FAILED:", what)
        sys.exit(1)
    print("ok:", what)


def count(img, name):
    return int(img.GetFieldData().GetArray(name).GetTuple1(0))


def periodic(img):
    a = img.GetFieldData().GetArray("PeriodicAxes")
    return tuple(int(a.GetTuple1(i)) for i in range(3))


def node_error(src, f):
    """Max |u - exact| / max |exact| over the nodes (texels == nodes), skipping singular nodes."""
    f.Update()
    img = f.GetOutputDataObject(0)
    grid = src.GetOutput()
    vel = img.GetPointData().GetArray("CSpaceVelocity")
    exact = grid.GetPointData().GetArray("ExactIndexVelocity")
    flags = img.GetPointData().GetArray("QualityFlags")
    scale = [img.GetFieldData().GetArray("TextureVelocityScale").GetTuple1(a) for a in range(3)]
    err = ref = 0.0
    for n in range(img.GetNumberOfPoints()):
        if int(flags.GetTuple1(n)) & 2:
            continue
        for a in range(3):
            if scale[a] == 0.0:
                continue
            e = exact.GetComponent(n, a)
            err = max(err, abs(vel.GetComponent(n, a) / scale[a] - e))
            ref = max(ref, abs(e))
    return err / ref


def main():
    src = vtkCurvilinearFlowSource()
    f = vtkCToCSpaceResample()
    f.SetInputConnection(src.GetOutputPort())
    f.SetOutputPrecision(DOUBLE)

    # Affine and sheared grids: exact to round-off.
    for case in (src.AFFINE, src.SHEARED):
        for linear in (False, True):
            src.SetCase(case)
            src.SetLinearFlow(linear)
            src.SetDimensions(7, 6, 5)
            err = node_error(src, f)
            check(err <= 1e-12, "%s %s flow exact (%.2e)" % (src.GetCaseAsString(),
                                                            "linear" if linear else "uniform", err))

    # Cylinder rotation: second order over three refinements.
    src.SetCaseToCylinder()
    errors = []
    for nt in (17, 33, 65, 129):
        src.SetDimensions(5, nt, 3)
        errors.append(node_error(src, f))
        check(periodic(f.GetOutputDataObject(0)) == (0, 1, 0), "theta seam detected (%d)" % nt)
    for a, b in zip(errors, errors[1:]):
        order = math.log2(a / b)
        check(order >= 1.8, "cylinder observed order %.3f" % order)

    # Singular axis: the paper's cylinder.
    src.SetCaseToPaperCylinder()
    src.SetDimensions(16, 16, 16)
    f.Update()
    img = f.GetOutputDataObject(0)
    check(count(img, "RegularisedNodes") == 256, "axis nodes regularised")
    check(count(img, "DegenerateCells") == 225, "axis cells degenerate")
    vel = img.GetPointData().GetArray("CSpaceVelocity")
    check(all(math.isfinite(vel.GetComponent(t, c)) for t in range(vel.GetNumberOfTuples())
              for c in range(3)), "finite output on the singular axis")

    # Folded cells.
    src.SetCaseToFolded()
    src.SetDimensions(9, 9, 9)
    f.Update()
    check(count(f.GetOutputDataObject(0), "FoldedCells") == 4, "4 folded cells")

    # Scale invariance.
    src.SetCaseToPotentialCylinder()
    src.SetDimensions(9, 33, 3)
    src.SetScale(1.0)
    f.Update()
    ref = f.GetOutputDataObject(0).GetPointData().GetArray("CSpaceVelocity")
    ref = [ref.GetComponent(t, c) for t in range(ref.GetNumberOfTuples()) for c in range(3)]
    vmax = max(abs(x) for x in ref)
    for s in (1e-6, 1e6):
        src.SetScale(s)
        f.Update()
        v = f.GetOutputDataObject(0).GetPointData().GetArray("CSpaceVelocity")
        cur = [v.GetComponent(t, c) for t in range(v.GetNumberOfTuples()) for c in range(3)]
        diff = max(abs(a - b) for a, b in zip(cur, ref)) / vmax
        check(diff <= 1e-9, "scale %g invariant (%.2e)" % (s, diff))
    src.SetScale(1.0)

    # Bad input: an error and a failed update, no crash.
    errors_seen = []

    def on_error(obj, event):
        errors_seen.append(event)

    bad = vtkCToCSpaceResample()
    bad.AddObserver(vtkCommand.ErrorEvent, on_error)
    bad.GetExecutive().AddObserver(vtkCommand.ErrorEvent, on_error)
    g = vtkStructuredGrid()
    src.SetCaseToAffine()
    src.SetDimensions(4, 4, 4)
    src.Update()
    g.DeepCopy(src.GetOutput())
    g.GetPointData().Initialize()
    bad.SetInputData(g)
    check(bad.GetExecutive().Update() == 0 and errors_seen, "missing vectors is an error")
    errors_seen.clear()
    g.DeepCopy(src.GetOutput())
    g.GetPoints().SetPoint(3, float("nan"), 0.0, 0.0)
    bad.SetInputData(g)
    check(bad.GetExecutive().Update() == 0 and errors_seen, "NaN coordinate is an error")
    errors_seen.clear()
    bad.SetInputData(src.GetOutput())
    bad.SetOutputDimensions(60000, 60000, 60000)
    check(bad.GetExecutive().Update() == 0 and errors_seen, "size guard")

    # Texture advection (CPU reference) from Python: dye round the cylinder, maximum principle.
    from curviflow import vtkTextureAdvection, vtkOpenGLTextureAdvection
    src.SetCaseToCylinder()
    src.SetDimensions(9, 33, 5)
    c2 = vtkCToCSpaceResample()
    c2.SetInputConnection(src.GetOutputPort())
    adv = vtkTextureAdvection()
    adv.SetInputConnection(c2.GetOutputPort())
    adv.SetInitialTexture(vtkTextureAdvection.DYE_SPHERE)
    adv.SetDyeCenter(4.0, 5.0, 2.0)
    adv.SetDyeRadius(1.5)
    adv.SetNumberOfSteps(16)
    adv.SetTimeStep(2 * math.pi / 64)
    adv.Update()
    tex = adv.GetOutput().GetPointData().GetArray("AdvectedTexture")
    lo, hi = tex.GetRange()
    check(0.0 <= lo and hi <= 1.0 and adv.GetLastBackend() == "CPU",
          "advection from Python keeps the range [0, 1] (%g, %g)" % (lo, hi))
    # The GPU backend (or its logged CPU fall-back) gives the same texture within 1e-4.
    gpu = vtkOpenGLTextureAdvection()
    gpu.SetInputConnection(c2.GetOutputPort())
    gpu.SetDyeCenter(4.0, 5.0, 2.0)
    gpu.SetInitialTexture(vtkTextureAdvection.DYE_SPHERE)
    gpu.SetDyeRadius(1.5)
    gpu.SetNumberOfSteps(16)
    gpu.SetTimeStep(2 * math.pi / 64)
    gpu.Update()
    g = gpu.GetOutput().GetPointData().GetArray("AdvectedTexture")
    diff = max(abs(g.GetTuple1(t) - tex.GetTuple1(t)) for t in range(tex.GetNumberOfTuples()))
    check(diff <= 1e-4, "%s backend matches the CPU (%.2e)" % (gpu.GetLastBackend(), diff))

    # Real data.
    data = os.environ.get("CURVIFLOW_DATA_DIR", "")
    if not os.path.exists(os.path.join(data, "bluntfin", "bluntfinxyz.bin")):
        print("shared/data not found: real-data checks skipped")
        return
    from vtkmodules.vtkIOParallel import vtkMultiBlockPLOT3DReader

    def read(xyz, q):
        r = vtkMultiBlockPLOT3DReader()
        r.SetXYZFileName(os.path.join(data, xyz))
        r.SetQFileName(os.path.join(data, q))
        r.AutoDetectFormatOn()
        r.SetVectorFunctionNumber(200)
        t = vtkCToCSpaceResample()
        t.SetInputConnection(r.GetOutputPort())
        t.SetInputArrayToProcess(0, 0, 0, vtkDataObject.FIELD_ASSOCIATION_POINTS, "Velocity")
        t.Update()
        return t.GetOutputDataObject(0).GetBlock(0)

    img = read("bluntfin/bluntfinxyz.bin", "bluntfin/bluntfinq.bin")
    check(count(img, "DegenerateCells") == 39 and count(img, "FoldedCells") == 0,
          "blunt fin: 39 degenerate junction cells")
    img = read("combustor/combxyz.bin", "combustor/combq.bin")
    check(count(img, "FoldedCells") == 2, "combustor: 2 folded cells")
    img = read("lox_post/postxyz.bin", "lox_post/postq.bin")
    check(periodic(img) == (0, 1, 0) and count(img, "BlankedNodes") == 0,
          "LOX post: j seam periodic, negative IBlank valid")
    mask = img.GetPointData().GetArray("ValidMask")
    check(mask.GetRange()[0] == 1.0, "LOX post: all texels valid")


if __name__ == "__main__":
    main()
    print("curviflow", curviflow.__name__, "Python checks passed")
