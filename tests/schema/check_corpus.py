#!/usr/bin/env python3
"""The JSON Schema and toonc agree on every preset of tests/schema/corpus/.

Each file is judged twice: by style_presets/toonc.schema.json through a real JSON Schema
validator (python3-jsonschema, draft 2020-12) and by `toonc check` (its JSON report says per
preset whether the preset was accepted). The file name states the expected verdict:

  valid_*      both accept
  invalid_*    both refuse
  exception_*  the schema accepts and toonc refuses, for a rule JSON Schema cannot express;
               every exception file names its rule in EXCEPTIONS below (and docs/preset.md
               lists the same rules)

usage: check_corpus.py TOONC CORPUS_DIR SCHEMA
"""
import json
import pathlib
import subprocess
import sys

import jsonschema

# The rules of toonc that no JSON Schema keyword can state, one corpus file each.
EXCEPTIONS = {
    "exception_band_thresholds_not_increasing": "band thresholds must increase (a relation between array items)",
    "exception_curve_x_not_increasing": "curve x values must increase (a relation between array items)",
    "exception_texture_file_missing": "a hatch texture must be a PNG file that exists and decodes",
    "exception_duplicate_key": "a key may appear once per object (JSON Schema sees the parsed object)",
}

toonc, corpus, schema_path = sys.argv[1], pathlib.Path(sys.argv[2]), sys.argv[3]
schema = json.loads(pathlib.Path(schema_path).read_text())
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)

files = sorted(corpus.glob("*.json"))
report = json.loads(subprocess.run([toonc, "--json", "check", *map(str, files)], capture_output=True, text=True).stdout)
toonc_accepts = {pathlib.Path(p["preset"]).stem: p["preset_ok"] for p in report["presets"]}

failures = 0
kinds = {"valid": 0, "invalid": 0, "exception": 0}
for f in files:
    name = f.stem
    kind = name.split("_", 1)[0]
    if kind not in kinds:
        print(f"{f}: error: the name must start with valid_, invalid_ or exception_")
        failures += 1
        continue
    kinds[kind] += 1
    schema_errors = list(validator.iter_errors(json.loads(f.read_text())))
    schema_ok, toonc_ok = not schema_errors, toonc_accepts.get(name)
    expected = {"valid": (True, True), "invalid": (False, False), "exception": (True, False)}[kind]
    if kind == "exception" and name not in EXCEPTIONS:
        print(f"{f}: error: an exception file must name its rule in EXCEPTIONS")
        failures += 1
    if (schema_ok, toonc_ok) != expected:
        failures += 1
        print(f"{f}: error: schema {'accepts' if schema_ok else 'refuses'}, toonc "
              f"{'accepts' if toonc_ok else 'refuses' if toonc_ok is False else 'did not report it'}; "
              f"expected {kind}")
        for e in schema_errors[:3]:
            print(f"  schema: /{'/'.join(map(str, e.path))}: {e.message[:200]}")
        for p in report["presets"]:
            if pathlib.Path(p["preset"]).stem == name:
                for d in p["diagnostics"][:3]:
                    print(f"  toonc: {d['line']}:{d['col']}: {d['message']}")

print(f"{len(files)} presets ({kinds['valid']} valid, {kinds['invalid']} invalid, {kinds['exception']} "
      f"exceptions): {failures} disagreements")
if len(files) < 60:
    print("error: the corpus needs at least 60 presets")
    failures += 1
sys.exit(1 if failures else 0)
