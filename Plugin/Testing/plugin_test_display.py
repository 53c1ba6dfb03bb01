# SPDX-License-Identifier: BSD-3-Clause
"""Imported first by the plugin's pvpython/pvbatch test scripts: holds the X display before
ParaView opens any window (Examples/Python/hold_display.py). The GUI runs those scripts through
--script, where this directory is not on the path: the import fails there, and Qt holds its
display itself."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "Examples", "Python"))
import hold_display  # noqa: E402

hold_display.hold()
