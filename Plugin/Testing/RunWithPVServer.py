# SPDX-License-Identifier: BSD-3-Clause
"""Starts an MPI pvserver on localhost, runs a client command that connects to it, stops the
server, and exits with the client's code (125, skipped, passes through).

    python3 RunWithPVServer.py MPIEXEC RANKS PVSERVER -- CLIENT_COMMAND... (@PORT@ in it: the port)

The server gets a free port; its start is awaited (its "Accepting connection" line, at most
StartSeconds); a server that dies or never accepts fails the test. The client runs at most
ClientSeconds."""
import socket
import subprocess
import sys
import time

StartSeconds = 60
ClientSeconds = 600


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def main():
    if "--" not in sys.argv or sys.argv.index("--") != 4:
        sys.exit(__doc__)
    mpiexec, ranks, pvserver = sys.argv[1:4]
    port = free_port()
    client = [a.replace("@PORT@", str(port)) for a in sys.argv[5:]]
    server = subprocess.Popen([mpiexec, "--allow-run-as-root", "--oversubscribe", "-np", ranks,
                               pvserver, f"--server-port={port}"],
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        start = time.time()
        for line in server.stdout:
            if "Accepting connection" in line:
                break
            if time.time() - start > StartSeconds:
                print("FAIL: pvserver did not accept connections within", StartSeconds, "s")
                return 1
        else:
            print("FAIL: pvserver ended before accepting connections")
            return 1
        print(f"pvserver on {ranks} ranks, port {port}")
        sys.stdout.flush()
        return subprocess.run(client, timeout=ClientSeconds).returncode
    finally:
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()


if __name__ == "__main__":
    sys.exit(main())
