#!/usr/bin/env python3
"""Validates every bundled preset against style_presets/toonc.schema.json with a real JSON
Schema validator (python3-jsonschema), and checks that a broken preset is rejected, so the
schema that editors use agrees with what toonc accepts."""
import json
import pathlib
import sys

import jsonschema

root = pathlib.Path(sys.argv[1])
schema = json.loads((root / "toonc.schema.json").read_text())
validator = jsonschema.Draft202012Validator(schema)
jsonschema.Draft202012Validator.check_schema(schema)

failures = 0
presets = sorted(p for p in root.glob("*.json") if not p.name.endswith(".schema.json"))
for preset in presets:
    errors = list(validator.iter_errors(json.loads(preset.read_text())))
    for e in errors:
        print(f"{preset}: error: {'/'.join(map(str, e.path))}: {e.message}")
    failures += bool(errors)

scene_schema = json.loads((root / "toonc.scene.schema.json").read_text())
jsonschema.Draft202012Validator.check_schema(scene_schema)
scene_validator = jsonschema.Draft202012Validator(scene_schema)
scenes = sorted((root.parent / "examples" / "scenes").glob("*.json"))
for scene in scenes:
    errors = list(scene_validator.iter_errors(json.loads(scene.read_text())))
    for e in errors:
        print(f"{scene}: error: {'/'.join(map(str, e.path))}: {e.message}")
    failures += bool(errors)
if not scenes:
    print("error: no example scenes found")
    failures += 1

broken = {"name": "x", "diffuse": {"mode": "stepp"}, "colour": "#fff"}
if validator.is_valid(broken):
    print("error: the schema accepts a preset with an unknown mode and an unknown field")
    failures += 1

print(f"{len(presets)} presets and {len(scenes)} scenes checked, {failures} failed")
sys.exit(1 if failures else 0)
