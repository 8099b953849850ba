#!/usr/bin/env python3
"""`toonc watch` in bounded time: builds a folder of presets, rebuilds the one saved, keeps going
(and keeps the previous outputs) when a preset is saved half-written, picks up a new preset,
and exits 0 on SIGTERM. Usage: watch_test.py TOONC"""
import json
import pathlib
import signal
import subprocess
import sys
import tempfile
import threading
import time

toonc = sys.argv[1]
DEADLINE_S = 60


def wait_for(what, condition):
    end = time.monotonic() + DEADLINE_S
    while time.monotonic() < end:
        if condition():
            return
        time.sleep(0.05)
    raise SystemExit(f"error: timed out waiting for {what}\nstderr so far:\n{''.join(stderr)}")


with tempfile.TemporaryDirectory() as tmp:
    tmp = pathlib.Path(tmp)
    looks, out = tmp / "looks", tmp / "out"
    looks.mkdir()
    (looks / "a.json").write_text('{"name": "a", "rim": {"strength": 0.5}}\n')
    proc = subprocess.Popen([toonc, "watch", str(looks), "-o", str(out), "--target", "glsl"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    stderr, stdout = [], []
    threading.Thread(target=lambda: stderr.extend(iter(proc.stderr.readline, "")), daemon=True).start()
    threading.Thread(target=lambda: stdout.extend(iter(proc.stdout.readline, "")), daemon=True).start()
    manifest = out / "a/manifest.json"
    try:
        wait_for("the first build", lambda: any("watching" in line for line in stderr))
        assert manifest.exists(), "".join(stderr)
        first = manifest.read_text()

        # An editor's save caught half-way: invalid JSON. Diagnostics, old outputs kept, still running.
        (looks / "a.json").write_text('{"name": "a", "rim": {"stren')
        wait_for("the half-written preset's diagnostics", lambda: any("not rebuilt" in line for line in stderr))
        assert any("a.json:1:" in line and "error:" in line for line in stderr), "".join(stderr)
        assert proc.poll() is None, "watch exited on a half-written preset"
        assert manifest.read_text() == first

        # The save completes: rebuilt with the new value.
        (looks / "a.json").write_text('{"name": "a", "rim": {"strength": 0.25}}\n')
        wait_for("the rebuild", lambda: manifest.read_text() != first)
        assert json.loads(manifest.read_text())["preset"]["name"] == "a"
        assert "0.25" in manifest.read_text()

        # A new preset in the watched folder is built too.
        (looks / "b.json").write_text('{"name": "b"}\n')
        wait_for("the new preset", lambda: (out / "b/glsl/toon.frag").exists())
    finally:
        proc.send_signal(signal.SIGTERM)
        code = proc.wait(timeout=10)
    assert code == 0, f"watch exited {code} on SIGTERM"
    assert any("wrote" in line for line in stdout), "".join(stdout)
print("ok: watch rebuilt on save, survived a half-written preset, stopped on SIGTERM")
