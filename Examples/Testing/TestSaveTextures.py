# SPDX-License-Identifier: BSD-3-Clause
"""curviflow-render --save-textures on a multi-block grid: textures.vtm holds one C-Space
texture (.vti, "AdvectedTexture") per block in the input's order, grid-textures.vtm the grid
blocks (.vts) with the texture at their nodes as the active point scalars; with one texel per
node (--factor 1) the node values are the texels' exactly; cspace.vtm holds each block's C-Space
velocity and quality flags. A folder that cannot be made is an
error. Usage: TestSaveTextures.py CURVIFLOW_RENDER OUT_DIR [DATA_DIR]; exit 125 without data."""
import os
import subprocess
import sys

from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataReader

render, out = sys.argv[1], sys.argv[2]
data = sys.argv[3] if len(sys.argv) > 3 else os.environ.get("CURVIFLOW_DATA_DIR", "")
xyz = os.path.join(data, "bluntfin_multiblock", "multi-bin.xyz")
if not os.path.exists(xyz):
    print("two-block blunt fin not found: skipped")
    sys.exit(125)
common = [render, "--xyz", xyz, "--q", xyz[:-4] + ".q", "--factor", "1", "--steps", "8",
          "--size", "160", "120", "--out", os.path.join(out, "picture")]
run = subprocess.run(common + ["--save-textures", os.path.join(out, "textures")],
                     capture_output=True, text=True)
print(run.stdout[-600:], run.stderr[-300:])
assert run.returncode == 0, run.returncode


def read(name):
    r = vtkXMLMultiBlockDataReader()
    r.SetFileName(os.path.join(out, "textures", name))
    r.Update()
    return r.GetOutput()


textures, grids = read("textures.vtm"), read("grid-textures.vtm")
assert textures.GetNumberOfBlocks() == 2 and grids.GetNumberOfBlocks() == 2
total = 0.0
for b in range(2):
    img, grid = textures.GetBlock(b), grids.GetBlock(b)
    assert img.IsA("vtkImageData") and grid.IsA("vtkStructuredGrid")
    assert img.GetDimensions() == grid.GetDimensions() == (8, 12, 12), img.GetDimensions()
    t = img.GetPointData().GetArray("AdvectedTexture")
    s = grid.GetPointData().GetScalars()
    assert s is not None and s.GetName() == "AdvectedTexture"
    worst = max(abs(t.GetValue(i) - s.GetValue(i)) for i in range(t.GetNumberOfTuples()))
    total += sum(s.GetValue(i) for i in range(s.GetNumberOfTuples()))
    print("block", b, "node values against texels: max difference", worst)
    assert worst == 0.0
assert total > 0.0, "the textures are blank"
cspace = read("cspace.vtm")
assert cspace.GetNumberOfBlocks() == 2
for b in range(2):
    pd = cspace.GetBlock(b).GetPointData()
    assert pd.GetArray("CSpaceVelocity").GetNumberOfComponents() == 3 and pd.GetArray("QualityFlags")

bad = subprocess.run(common + ["--save-textures", os.path.join(out, "picture", "curviflow.png")],
                     capture_output=True, text=True)
assert bad.returncode != 0 and "cannot create the texture folder" in bad.stderr, bad.stderr
print("--save-textures: 2 blocks of 3 files written and read back; a bad folder is an error")
