# SPDX-License-Identifier: BSD-3-Clause
"""Every PrintSelf prints every property (issue 26, item 6).

For every VTK class of the curviflow Python package that can be created, this reads the
class's own header (<ClassName>.h, found under the source tree) for the properties it
declares: the vtkSet*Macro, vtkGet*Macro and vtkBooleanMacro ones, and every explicit
SetX(...)/GetX(...) pair. str(obj) (PrintSelf) must print each of them as a line that starts
with its name and a colon ("  Name: ..."). The missing names are printed per class; the exit
code is 1 if any is missing, 125 (skip) if no class could be created, else 0.

    python3 TestPrintSelf.py [SOURCE_DIR]

SOURCE_DIR defaults to this script's parent folder's parent (the project's root).
"""
import os
import re
import sys

try:
    import curviflow
    from vtkmodules.vtkCommonCore import vtkObjectBase
except ImportError as error:
    print("FAIL cannot import curviflow (PYTHONPATH: the build's lib/python3/dist-packages): "
          + str(error))
    sys.exit(1)

SOURCE_DIR = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else
                             os.path.join(os.path.dirname(__file__), os.pardir))

# vtkSetMacro(Name, ...), vtkSetClampMacro, vtkSetVector3Macro, vtkSetStringMacro,
# vtkSetObjectMacro, vtkGet*Macro, vtkBooleanMacro, ...: the first argument is the property.
MACRO = re.compile(r"\bvtk(?:Set|Get)\w*Macro\s*\(\s*(\w+)|\bvtkBooleanMacro\s*\(\s*(\w+)")
# Explicit accessors: "Set<Name>(" and "Get<Name>(" declared in the same header.
SETTER = re.compile(r"\bSet([A-Z]\w*)\s*\(")
GETTER = re.compile(r"\bGet([A-Z]\w*)\s*\(")
# Accessor pairs that are pipeline or VTK plumbing, not properties of the class.
PLUMBING = {"InputData", "InputConnection", "InputArrayToProcess", "InputDataObject"}


def find_header(name):
    """The path of <name>.h under SOURCE_DIR, build folders (CMakeCache.txt) left out."""
    wanted = name + ".h"
    for root, dirs, files in os.walk(SOURCE_DIR):
        dirs[:] = sorted(d for d in dirs if not d.startswith(".")
                         and not os.path.exists(os.path.join(root, d, "CMakeCache.txt")))
        if wanted in files:
            return os.path.join(root, wanted)
    return None


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def declared_properties(header):
    with open(header, encoding="utf-8") as f:
        code = strip_comments(f.read())
    names = []
    for m in MACRO.finditer(code):
        names.append(m.group(1) or m.group(2))
    setters = set(SETTER.findall(code))
    getters = set(GETTER.findall(code))
    names.extend(sorted((setters & getters) - PLUMBING))
    unique = []
    for n in names:
        if n not in unique:
            unique.append(n)
    return unique


def main():
    missing_total = 0
    checked = []
    skipped = []
    for name in sorted(dir(curviflow)):
        cls = getattr(curviflow, name)
        if not name.startswith("vtk") or not isinstance(cls, type) \
                or not issubclass(cls, vtkObjectBase):
            continue
        try:
            obj = cls()
        except Exception as error:  # abstract classes, or creation that needs a display
            skipped.append("%s (not created: %s)" % (name, str(error).splitlines()[0]))
            continue
        header = find_header(name)
        if not header:
            skipped.append("%s (no %s.h under %s)" % (name, name, SOURCE_DIR))
            continue
        printed = str(obj)
        properties = declared_properties(header)
        missing = [p for p in properties
                   if not re.search(r"^\s*" + re.escape(p) + r":", printed, re.M)]
        checked.append(name)
        if missing:
            missing_total += len(missing)
            print("FAIL %s (%s): %d of %d properties not printed: %s"
                  % (name, os.path.relpath(header, SOURCE_DIR), len(missing), len(properties),
                     " ".join(missing)))
        else:
            print("ok   %s: all %d properties printed" % (name, len(properties)))
    for s in skipped:
        print("skip " + s)
    if not checked:
        print("SKIP no class of the curviflow package could be created")
        return 125
    if missing_total:
        print("FAIL %d properties missing from PrintSelf in %d classes checked"
              % (missing_total, len(checked)))
        return 1
    print("ok   every property printed in the %d classes checked" % len(checked))
    return 0


if __name__ == "__main__":
    sys.exit(main())
