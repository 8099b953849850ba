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
presets = sorted(p for p in root.glob("*.json") if p.name != "toonc.schema.json")
for preset in presets:
    errors = list(validator.iter_errors(json.loads(preset.read_text())))
    for e in errors:
        print(f"{preset}: error: {'/'.join(map(str, e.path))}: {e.message}")
    failures += bool(errors)

broken = {"name": "x", "diffuse": {"mode": "stepp"}, "colour": "#fff"}
if validator.is_valid(broken):
    print("error: the schema accepts a preset with an unknown mode and an unknown field")
    failures += 1

print(f"{len(presets) - failures} presets valid, {failures} failed")
sys.exit(1 if failures else 0)
