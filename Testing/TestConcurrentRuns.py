# SPDX-License-Identifier: BSD-3-Clause
"""The same command gives the same picture, whatever else the machine runs: COMMAND runs alone,
then COPIES times at once (all under the one X display of the test), and every run's PNG must
equal the lone run's byte for byte. The automatic choices (texture size, backend, step) follow
a deterministic rule, not timings (Rendering/CurviFlowTextureBudget.h), so the load of the
concurrent runs must not change them.

    TestConcurrentRuns.py OUT_DIR COPIES PNG_NAME -- COMMAND ... [--copies COPY_COMMAND ...]

With --copies, the copies run COPY_COMMAND instead (the same scene another way: under
mpiexec, say), against the lone run of COMMAND. Each run gets its own folder OUT_DIR/run-N, which replaces @OUT@ in COMMAND; the picture is
OUT_DIR/run-N/PNG_NAME. A run that exits non-zero (or by a signal) fails the test; a run that
exits 125 (skipped: no data) skips it.
"""
import filecmp
import os
import shutil
import subprocess
import sys

Deadline = 600  # seconds for all runs together


def fail(why):
    print("FAIL:", why)
    sys.exit(1)


def start(command, out):
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    args = [a.replace("@OUT@", out) for a in command]
    log = open(os.path.join(out, "log.txt"), "w")
    return subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT), log


def finish(runs):
    for n, (process, log) in enumerate(runs):
        try:
            code = process.wait(timeout=Deadline)
        except subprocess.TimeoutExpired:
            for p, _ in runs:
                p.kill()
            fail(f"run {n} took over {Deadline} s")
        log.close()
        if code == 125:
            print("SKIP: the command skipped (exit 125)")
            sys.exit(125)
        if code != 0:
            with open(log.name) as f:
                print(f.read()[-3000:])
            fail(f"run {n} exited with {code}")


def main():
    if len(sys.argv) < 6 or sys.argv[4] != "--":
        sys.exit("usage: TestConcurrentRuns.py OUT_DIR COPIES PNG_NAME -- COMMAND ...")
    out, copies, name, command = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[5:]
    copy = command
    if "--copies" in command:
        at = command.index("--copies")
        command, copy = command[:at], command[at + 1:]
    lone = os.path.join(out, "run-0")
    finish([start(command, lone)])
    together = [os.path.join(out, f"run-{n + 1}") for n in range(copies)]
    finish([start(copy, d) for d in together])
    reference = os.path.join(lone, name)
    if not os.path.exists(reference):
        fail(f"the lone run wrote no {reference}")
    differ = [d for d in together
              if not os.path.exists(os.path.join(d, name))
              or not filecmp.cmp(reference, os.path.join(d, name), shallow=False)]
    print(f"{copies} runs at once against the lone run: {copies - len(differ)} the same picture "
          f"byte for byte")
    if differ:
        fail("a different picture in " + ", ".join(differ))
    print("PASS")


main()
