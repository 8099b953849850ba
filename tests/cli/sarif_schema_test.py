#!/usr/bin/env python3
"""`toonc --diagnostics-format sarif` against the official SARIF 2.1.0 JSON Schema.

Usage: sarif_schema_test.py TOONC SCHEMA
The schema is installed by scripts/install-sarif-schema.sh (scripts/test.sh runs it). Each case
is a real toonc run: a clean check, a bad preset, committed outputs that differ, a shader file
that fails, and a usage error; every log must validate and carry what the case implies.
"""
import json
import os
import pathlib
import subprocess
import sys
import tempfile

import jsonschema

toonc, schema_path = sys.argv[1], pathlib.Path(sys.argv[2])
if not schema_path.is_file():
    sys.exit(f"error: no SARIF schema at {schema_path}; run `bash scripts/install-sarif-schema.sh`")
schema = json.loads(schema_path.read_text())
validator = jsonschema.Draft4Validator(schema)
root = pathlib.Path(__file__).resolve().parents[2]


def sarif(*args, expect_code):
    run = subprocess.run([toonc, "--diagnostics-format", "sarif", *args], capture_output=True, text=True, timeout=120)
    assert run.returncode == expect_code, f"{args}: exit {run.returncode}, expected {expect_code}\n{run.stderr}"
    log = json.loads(run.stdout)
    errors = sorted(validator.iter_errors(log), key=lambda e: list(e.path))
    assert not errors, f"{args}: not valid SARIF 2.1.0:\n" + "\n".join(
        f"  {list(e.path)}: {e.message}" for e in errors[:10])
    return log["runs"][0]


with tempfile.TemporaryDirectory() as tmp:
    tmp = pathlib.Path(tmp)
    study = str(root / "style_presets/study.json")

    run = sarif("check", "--target", "glsl", study, expect_code=0)
    assert run["results"] == [] and run["invocations"][0]["executionSuccessful"]

    bad = tmp / "bad file.json"
    bad.write_text('{\n  "name": "bad",\n  "rim": {"spread": 7},\n  "base_colour": "#fff"\n}\n')
    run = sarif("check", str(bad), expect_code=3)
    assert len(run["results"]) >= 2, run["results"]
    for result in run["results"]:
        assert result["ruleId"] == "preset"
        location = result["locations"][0]["physicalLocation"]
        assert location["artifactLocation"]["uri"].endswith("bad%20file.json"), location
        assert location["region"]["endColumn"] > location["region"]["startColumn"], location

    out = tmp / "out"
    subprocess.run([toonc, "build", "--target", "glsl", study, "-o", str(out)], check=True, capture_output=True)
    frag = out / "study/glsl/toon.frag"
    frag.write_text(frag.read_text() + "// edited\n")
    run = sarif("check", "--target", "glsl", study, "--against", str(out), expect_code=7)
    assert any(r["ruleId"] == "hand-edited-output" for r in run["results"]), run["results"]

    frag.write_text(frag.read_text() + "not glsl;\n")
    run = sarif("validate", str(frag), expect_code=4)
    assert run["results"] and all(r["ruleId"] == "shader" for r in run["results"])

    run = sarif("check", "--tagret", "glsl", study, expect_code=2)
    notes = run["invocations"][0]["toolExecutionNotifications"]
    assert "did you mean" in notes[0]["message"]["text"], notes

print("ok: every SARIF log validates against", schema_path.name)
