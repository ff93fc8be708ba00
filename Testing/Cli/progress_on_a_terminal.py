#!/usr/bin/env python3
"""`shadekit render` shows a CPU render's progress by default when stderr is a terminal.

usage: progress_on_a_terminal.py SHADEKIT SCENE OUTPUT

Runs a small path trace with stderr on a pseudo-terminal and no --progress, and expects the
progress line there (and the image written); --no-progress on the same terminal must print none.
"""
import os
import pty
import subprocess
import sys


def render(command):
    """The command's exit status and what it wrote to its terminal."""
    leader, follower = pty.openpty()
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=follower)
    os.close(follower)
    seen = b""
    while True:
        try:
            chunk = os.read(leader, 1024)
        except OSError:  # EIO: the terminal's other end closed
            break
        if not chunk:
            break
        seen += chunk
    os.close(leader)
    return process.wait(timeout=120), seen.decode(errors="replace")


def main():
    shadekit, scene, output = sys.argv[1:4]
    base = [shadekit, "render", scene, "-o", output, "--size", "48x32", "--renderer", "pathtrace",
            "--samples", "4"]
    if os.path.exists(output):
        os.remove(output)
    status, seen = render(base)
    if status != 0 or "tracing:" not in seen or "100%" not in seen or not os.path.exists(output):
        print("FAIL: on a terminal, expected the progress line and an image; status %d, %r" % (status, seen))
        return 1
    status, quiet = render(base + ["--no-progress"])
    if status != 0 or "tracing" in quiet:
        print("FAIL: --no-progress on a terminal printed %r (status %d)" % (quiet, status))
        return 1
    print("progress on a terminal by default: %r; none with --no-progress" % seen.strip()[-40:])
    return 0


if __name__ == "__main__":
    sys.exit(main())
