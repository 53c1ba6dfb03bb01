// SPDX-License-Identifier: BSD-3-Clause
// Linked into every rendering test driver and benchmark: the process holds its own X display
// connection from its start (vtkCurviFlowGPUContext::HoldDisplay), so that an X server without
// -noreset, shared by tests that run in parallel, neither resets between one test's windows
// nor refuses its first window while another test's exit resets it (VTK's X window aborts
// the process when its connection is refused). Without a display this does nothing; the
// tests then report that themselves.
#include "vtkCurviFlowGPUContext.h"

namespace
{
[[maybe_unused]] const bool DisplayHeld = vtkCurviFlowGPUContext::HoldDisplay();
}
