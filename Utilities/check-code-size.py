#!/usr/bin/env python3
"""Checks the project's size rules: no source file over MAX_FILE_LINES lines and no function
over MAX_FUNCTION_LINES lines (a function body is a '{' at column 0 up to the next '}' at
column 0, the layout clang-format gives with the repo's .clang-format).

usage: check-code-size.py [FILE...]   (default: every tracked .h/.cxx/.glsl/.py file)
Exit status 1 when a rule is broken, listing each offender."""
import pathlib
import re
import subprocess
import sys

MAX_FILE_LINES = 800
MAX_FUNCTION_LINES = 120
NOT_A_FUNCTION = re.compile(r"^(namespace|struct|class|enum|union|extern)\b")


def signature_line(lines, brace):
    """Index of the first line of the declaration that opens the body at @p brace."""
    k = brace - 1
    while k > 0 and not re.match(r"^[A-Za-z_~]", lines[k]):
        k -= 1
    return k


def long_functions(path, lines):
    found = []
    i = 0
    while i < len(lines):
        if lines[i] == "{":
            k = signature_line(lines, i)
            end = i + 1
            while end < len(lines) and not lines[end].startswith("}"):
                end += 1
            sig = lines[k]
            is_function = not NOT_A_FUNCTION.match(sig) and "=" not in sig.split("(")[0]
            if is_function and end - i + 1 > MAX_FUNCTION_LINES:
                found.append(f"{path}:{k + 1}: function of {end - i + 1} lines: {sig.strip()[:80]}")
            i = end
        i += 1
    return found


def tracked_files(root):
    """The project's sources: git's tracked files, or (outside a git checkout) every source
    file below the project's own folders."""
    patterns = ["*.h", "*.cxx", "*.glsl", "*.py"]
    try:
        out = subprocess.run(["git", "ls-files"] + patterns, cwd=root, capture_output=True,
            text=True, check=True).stdout.split()
        if out:
            return out
    except (OSError, subprocess.CalledProcessError):
        pass
    folders = ["Benchmarks", "Examples", "Filters", "Kernels", "Python", "Rendering", "Testing",
        "Utilities"]
    return sorted(str(p.relative_to(root)) for f in folders for pat in patterns
        for p in (root / f).rglob(pat))


def main(argv):
    root = pathlib.Path(__file__).resolve().parent.parent
    files = argv or tracked_files(root)
    problems = []
    for name in files:
        path = root / name if not pathlib.Path(name).is_absolute() else pathlib.Path(name)
        if not path.exists():
            continue
        lines = path.read_text().splitlines()
        if len(lines) > MAX_FILE_LINES:
            problems.append(f"{name}: {len(lines)} lines (at most {MAX_FILE_LINES})")
        if path.suffix in (".h", ".cxx"):
            problems.extend(long_functions(name, lines))
    for p in problems:
        print(p)
    print(f"{len(problems)} size problems in {len(files)} files")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
