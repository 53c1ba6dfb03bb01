# SPDX-License-Identifier: BSD-3-Clause
"""A fuzz test of vtkCurviFlowReader's paths: seeded random byte flips (mostly in the header)
and truncations of real files, the PLOT3D grid or solution file (the blunt fin, the two-block
fin), a .vts, a .vtm of two blocks and an unsteady CGNS file (written by curviflow-series, when
given); each read runs in a process of its own, and none may end in a signal or hang.
A read either succeeds or fails with a message (the reader's GetLastError). VTK's warning
display is off in the readers' processes, so no check relies on VTK's error events.

    TestReaderFuzz.py DATA_DIR WORK_DIR [CASES [CURVIFLOW_SERIES]]
        (default 48 cases; exit 125 without data)
    TestReaderFuzz.py --one XYZ_OR_DATA [Q]          (one read, for the cases)
"""
import os
import random
import shutil
import subprocess
import sys
import time

Seconds = 60  # per read
HeaderBytes = 64  # flips land in the first HeaderBytes bytes 70 % of the time


def one(path, q):
    from vtkmodules.vtkCommonCore import vtkObject
    from curviflow import vtkCurviFlowReader
    vtkObject.GlobalWarningDisplayOff()
    r = vtkCurviFlowReader()
    r.SetFileName(path)
    r.SetQFileName(q)
    ok = r.GetExecutive().Update()
    print("read" if ok else "refused: " + r.GetLastError())
    sys.exit(0 if ok or r.GetLastError() else 3)  # (3: a failure without a message)


def mutate(data, rng):
    b = bytearray(data)
    if rng.random() < 0.3:
        return bytes(b[: rng.randrange(len(b))])
    for _ in range(rng.randint(1, 8)):
        pos = rng.randrange(min(len(b), HeaderBytes)) if rng.random() < 0.7 else rng.randrange(len(b))
        b[pos] ^= 1 << rng.randrange(8)
    return bytes(b)


def write_vts(path):
    from curviflow import vtkCurvilinearFlowSource
    from vtkmodules.vtkIOXML import vtkXMLStructuredGridWriter
    src = vtkCurvilinearFlowSource()
    src.SetCaseToCylinder()
    src.SetDimensions(9, 17, 5)
    w = vtkXMLStructuredGridWriter()
    w.SetInputConnection(src.GetOutputPort())
    w.SetDataModeToBinary()
    w.SetFileName(path)
    w.Write()


def write_vtm(path):
    from curviflow import vtkCurvilinearFlowSource
    from vtkmodules.vtkCommonDataModel import vtkMultiBlockDataSet
    from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataWriter
    blocks = vtkMultiBlockDataSet()
    for b in range(2):
        src = vtkCurvilinearFlowSource()
        src.SetDimensions(7 + b, 9, 5)
        src.Update()
        blocks.SetBlock(b, src.GetOutput())
    w = vtkXMLMultiBlockDataWriter()
    w.SetInputData(blocks)
    w.SetDataModeToAscii()  # (the text a flip in the header can break: the blocks' own XML)
    w.SetFileName(path)
    w.Write()


def write_cgns(series, path):
    subprocess.run([series, "--case", "double-gyre", "--dims", "6", "5", "3", "--steps", "2",
                    "--out", path], check=True, stdout=subprocess.DEVNULL)


def main():
    data, work = sys.argv[1], sys.argv[2]
    cases = int(sys.argv[3]) if len(sys.argv) > 3 else 48
    fin = [os.path.join(data, "bluntfin", f) for f in ("bluntfinxyz.bin", "bluntfinq.bin")]
    two = [os.path.join(data, "bluntfin_multiblock", f) for f in ("multi-bin.xyz", "multi-bin.q")]
    if not all(os.path.exists(f) for f in fin + two):
        print("SKIP: no blunt fin data in", data)
        sys.exit(125)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    vts = os.path.join(work, "grid.vts")
    write_vts(vts)
    vtm = os.path.join(work, "blocks.vtm")
    write_vtm(vtm)
    kinds = [("fin grid", fin, 0), ("fin solution", fin, 1), ("two-block grid", two, 0),
             ("two-block solution", two, 1), (".vts", [vts], 0), (".vtm", [vtm], 0)]
    if len(sys.argv) > 4:
        cgns = os.path.join(work, "gyre.cgns")
        write_cgns(sys.argv[4], cgns)
        kinds.append((".cgns", [cgns], 0))
    failures, outcomes = [], {"read": 0, "refused": 0}
    start = time.time()
    for seed in range(cases):
        name, files, which = kinds[seed % len(kinds)]
        rng = random.Random(seed)
        paths = []
        for n, f in enumerate(files):
            out = os.path.join(work, "%d-%d%s" % (seed, n, os.path.splitext(f)[1]))
            with open(f, "rb") as src, open(out, "wb") as dst:
                raw = src.read()
                dst.write(mutate(raw, rng) if n == which else raw)
            paths.append(out)
        args = [sys.executable, os.path.abspath(__file__), "--one"] + paths
        try:
            p = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                               timeout=Seconds)
            text = p.stdout.decode("utf-8", "replace").strip()
            if p.returncode != 0:
                failures.append("case %d (%s): exit %d %s" % (seed, name, p.returncode, text))
            else:
                outcomes["read" if text.startswith("read") else "refused"] += 1
        except subprocess.TimeoutExpired:
            failures.append("case %d (%s): no answer in %d s" % (seed, name, Seconds))
        for f in paths:
            os.remove(f)
    print("%d cases in %.0f s: %d read, %d refused with a message, %d failed"
          % (cases, time.time() - start, outcomes["read"], outcomes["refused"], len(failures)))
    for f in failures:
        print("FAIL:", f)
    sys.exit(1 if failures else 0)


if len(sys.argv) > 1 and sys.argv[1] == "--one":
    one(sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else "")
else:
    main()
