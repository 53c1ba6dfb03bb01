# SPDX-License-Identifier: BSD-3-Clause
"""Hold an X display connection for the whole test (as the C++ tests' CurviFlowHoldDisplay
does): an X server without -noreset resets when its last client leaves, and ParaView opens and
closes a probe window before its view's, whose connection is then refused while the server
resets (VTK aborts the process). Without X (no DISPLAY, no libX11) this does nothing."""
import ctypes
import ctypes.util
import os

_held = None


def hold():
    global _held
    if _held is not None or not os.environ.get("DISPLAY"):
        return
    name = ctypes.util.find_library("X11")
    if not name:
        return
    x11 = ctypes.CDLL(name)
    x11.XOpenDisplay.restype = ctypes.c_void_p
    x11.XOpenDisplay.argtypes = [ctypes.c_char_p]
    _held = x11.XOpenDisplay(None)
