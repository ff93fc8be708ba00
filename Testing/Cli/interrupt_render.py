#!/usr/bin/env python3
"""A long CPU render of `shadekit render`, interrupted once its progress line shows.

usage: interrupt_render.py SHADEKIT SCENE WORK_DIR pathtrace|radiosity SIGINT|SIGTERM

The render must print its progress (--progress), stop within 10 s of the signal, exit with
128 + the signal's number, name the scene and the signal on its one stderr line, and leave no
image. For radiosity the scene is copied into WORK_DIR with a solve that would take hours.
"""
import json
import os
import re
import signal
import subprocess
import sys
import time


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def main():
    shadekit, scene, work, kind, signal_name = sys.argv[1:6]
    os.makedirs(work, exist_ok=True)
    output = os.path.join(work, "interrupted-%s-%s.png" % (kind, signal_name))
    if os.path.exists(output):
        os.remove(output)
    command = [shadekit, "render", scene, "-o", output, "--progress"]
    if kind == "pathtrace":
        command += ["--renderer", "pathtrace", "--samples", "65536"]
        progress = "tracing:"
    else:
        with open(scene) as f:
            description = json.load(f)
        description.pop("$schema", None)
        description["renderer"] = "radiosity"
        description["radiosity"].update(patch_size=4, convergence=1e-9, max_iterations=10000000)
        command[2] = os.path.join(work, "interrupted-radiosity.json")
        with open(command[2], "w") as f:
            json.dump(description, f)
        progress = "radiosity:"
    sig = getattr(signal, signal_name)
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    seen = b""
    deadline = time.monotonic() + 300
    while progress.encode() not in seen:
        chunk = os.read(process.stderr.fileno(), 256)
        if not chunk:
            fail("the render ended before its progress showed: %r" % seen.decode(errors="replace"))
        seen += chunk
        if time.monotonic() > deadline:
            process.kill()
            fail("no progress line within 300 s")
    process.send_signal(sig)
    started = time.monotonic()
    try:
        _, rest = process.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        process.kill()
        fail("still running 60 s after %s" % signal_name)
    stopped = time.monotonic() - started
    if stopped > 10:
        fail("took %.1f s to stop after %s (an abort is checked at every pixel and every shot)" % (
            stopped, signal_name))
    errors = (seen + rest).decode(errors="replace")
    if process.returncode != 128 + sig:
        fail("exit status %d, expected %d; stderr: %r" % (process.returncode, 128 + sig, errors))
    line = errors.split("\r")[-1].strip()
    if not re.search(r"shadekit render: .*%s: interrupted by %s, no image written$" % (
            re.escape(os.path.basename(command[2])), signal_name), line):
        fail("unexpected message: %r" % line)
    if os.path.exists(output):
        fail(output + " was written")
    print("%s stopped by %s %.2f s after it, exit status %d, no image: %s" % (
        kind, signal_name, stopped, process.returncode, line))


if __name__ == "__main__":
    main()
