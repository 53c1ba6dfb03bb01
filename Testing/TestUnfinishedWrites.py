# SPDX-License-Identifier: BSD-3-Clause
"""curviflow-render's writes that cannot complete leave no partial file under a final name
(Examples/CurviFlowSafeFile.h: each file is written under a temporary name and renamed when
whole). Run under an X display.

    TestUnfinishedWrites.py CURVIFLOW_RENDER WORK_DIR signals
        SIGINT during the advection: exit 130 within Deadline seconds, "interrupted", no
        picture, no temporary file; SIGTERM while frames and a movie are written: exit 143
        within Deadline seconds plus the longest time between two frames (the frame in flight
        is finished), the frames written so far whole, no movie, no temporary file.
    TestUnfinishedWrites.py CURVIFLOW_RENDER WORK_DIR disk
        a full disk (a tmpfs of 8 KiB) and a read-only folder (the tmpfs remounted read-only):
        "cannot write", exit 1, no picture, no temporary file; the textures (--save-textures)
        and the Python example (curviflow_picture.py) into the full disk: the same, no .vtm. Exit 125 (skipped) where a tmpfs
        cannot be mounted (not root, or a container that forbids it).
"""
import os
import shutil
import signal
import subprocess
import sys
import time

from vtkmodules.vtkIOImage import vtkPNGReader

RENDER, WORK, PART = sys.argv[1], sys.argv[2], sys.argv[3]
HERE = os.path.dirname(os.path.abspath(__file__))
Deadline = 5.0  # seconds from the signal to the exit
failures = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        failures.append(what)


def leftovers(folder):
    """Temporary files left anywhere under @p folder."""
    found = []
    for root, _, files in os.walk(folder):
        found += [os.path.join(root, f) for f in files if ".partial-" in f]
    return found


def whole_png(path):
    r = vtkPNGReader()
    if not r.CanReadFile(path):
        return False
    r.SetFileName(path)
    r.Update()
    return r.GetOutput().GetDimensions()[:2] == (160, 120)


def stop(args, sig, ready):
    """Runs @p args, sends @p sig once @p ready() holds; (exit code, seconds to exit, output)."""
    p = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    start = time.time()
    while not ready() and p.poll() is None and time.time() - start < 120:
        time.sleep(0.1)
    sent = time.time()
    p.send_signal(sig)
    try:
        out, _ = p.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        p.kill()
        out, _ = p.communicate()
    return p.returncode, time.time() - sent, out.decode("utf-8", "replace")


def signals():
    small = [RENDER, "--size", "160", "120", "--factor", "1"]
    out = os.path.join(WORK, "sigint")
    began = time.time()
    code, seconds, text = stop(small + ["--steps", "100000", "--out", out], signal.SIGINT,
                               lambda: time.time() - began > 4.0)
    check(code == 130 and seconds < Deadline and "interrupted (SIGINT)" in text,
          "SIGINT during the advection: exit %s after %.2f s, says so" % (code, seconds))
    check(not os.path.exists(os.path.join(out, "curviflow.png")) and not leftovers(WORK),
          "SIGINT: no picture, no temporary file")
    out = os.path.join(WORK, "sigterm")
    movie = os.path.join(WORK, "sigterm.ogv")
    frames = lambda: [f for f in os.listdir(out) if f.startswith("curviflow-")] \
        if os.path.isdir(out) else []
    code, seconds, text = stop(small + ["--steps", "8", "--frames", "400", "--movie", movie,
                                        "--out", out], signal.SIGTERM, lambda: len(frames()) >= 3)
    written = sorted(frames())
    # The frame in flight is finished first: the deadline adds the longest time between two
    # frames written (the machine's load, not the program, sets it; ignoring the signal would
    # take ~400 of them).
    times = sorted(os.path.getmtime(os.path.join(out, f)) for f in written)
    period = max((b - a for a, b in zip(times, times[1:])), default=0.0)
    check(code == 143 and seconds < Deadline + period and "terminated (SIGTERM)" in text,
          "SIGTERM while writing frames: exit %s after %.2f s (a frame took up to %.2f s), says so"
          % (code, seconds, period))
    check(len(written) >= 3 and all(whole_png(os.path.join(out, f)) for f in written),
          "SIGTERM: the %d frames written are whole" % len(written))
    check(not os.path.exists(movie) and not leftovers(WORK), "SIGTERM: no movie, no temporary file")


def disk():
    mnt = os.path.join(WORK, "small-disk")
    os.makedirs(mnt, exist_ok=True)
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=8k", "tmpfs", mnt],
                      stderr=subprocess.DEVNULL).returncode != 0:
        print("SKIP: cannot mount a tmpfs here (needs root outside a restricted container)")
        sys.exit(125)
    try:
        # The textures (--save-textures) into the full disk, the picture elsewhere.
        tex = os.path.join(mnt, "tex")
        p = subprocess.run([RENDER, "--size", "160", "120", "--steps", "4", "--factor", "1",
                            "--out", os.path.join(WORK, "out"), "--save-textures", tex],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=300)
        text = p.stdout.decode("utf-8", "replace")
        check(p.returncode == 1 and "cannot write" in text and "wrote:" not in text,
              "textures on a full disk: exit %d, 'cannot write', no 'wrote:'" % p.returncode)
        vtm = [f for _, _, files in os.walk(mnt) for f in files if f.endswith(".vtm")]
        staging = [d for _, dirs, _ in os.walk(mnt) for d in dirs if ".partial-" in d]
        check(not vtm and not staging and not leftovers(mnt),
              "textures on a full disk: no .vtm, no staging folder, no temporary file")
        # The Python example (Examples/Python/safe_png.py) into the full disk, on its default
        # data (the blunt fin, where the shared data are).
        picture = os.path.join(HERE, "..", "Examples", "Python", "curviflow_picture.py")
        fin = os.path.join(HERE, "..", "..", "shared", "data", "bluntfin", "bluntfinxyz.bin")
        if os.path.exists(fin):
            p = subprocess.run([sys.executable, picture, "--size", "160", "120", "--steps", "4",
                                "--factor", "1", "--out", os.path.join(mnt, "py.png")],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=300)
            text = p.stdout.decode("utf-8", "replace")
            check(p.returncode == 1 and "cannot write" in text and
                  not os.path.exists(os.path.join(mnt, "py.png")) and not leftovers(mnt),
                  "the Python example on a full disk: exit %d, 'cannot write', nothing left"
                  % p.returncode)
        else:
            print("skip the Python example on a full disk: no blunt fin at " + fin)
        for state in ("full", "read-only"):
            if state == "read-only":
                subprocess.run(["mount", "-o", "remount,ro", mnt], check=True)
            out = os.path.join(mnt, "out")
            p = subprocess.run([RENDER, "--size", "400", "300", "--steps", "4", "--factor", "1",
                                "--out", out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                               timeout=300)
            text = p.stdout.decode("utf-8", "replace")
            check(p.returncode == 1 and "cannot write" in text and "wrote:" not in text,
                  "a %s disk: exit %d, 'cannot write', no 'wrote:'" % (state, p.returncode))
            check(not os.path.exists(os.path.join(out, "curviflow.png")) and not leftovers(mnt),
                  "a %s disk: no picture, no temporary file" % state)
    finally:
        subprocess.run(["umount", mnt])


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
signals() if PART == "signals" else disk()
if failures:
    print("FAIL: %d checks" % len(failures))
    sys.exit(1)
print("PASS")
