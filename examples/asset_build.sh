#!/usr/bin/env bash
# asset_build.sh: what an asset pipeline step calls to turn toonc presets into shaders.
#
#   examples/asset_build.sh [-o OUT_DIR] PRESET.json...
#
# Builds every preset in one `toonc --json build` run (all or nothing), stops with toonc's exit
# code on failure after printing its diagnostics, and on success reads each preset's
# manifest.json to list the GLSL files with the resources they bind, the material uniforms
# and the textures the host has to supply.
#
# Environment: TOONC = the toonc binary (default: `toonc` on PATH, else ../build/toonc beside
# this script). Needs bash and python3. Exit codes are toonc's (docs/cli.md).
set -euo pipefail

out_dir="build/shaders"
if [[ "${1:-}" == "-o" ]]; then
  [[ $# -ge 2 ]] || { echo "asset_build.sh: -o needs a folder" >&2; exit 2; }
  out_dir="$2"
  shift 2
fi
if [[ $# -eq 0 ]]; then
  echo "usage: asset_build.sh [-o OUT_DIR] PRESET.json..." >&2
  exit 2
fi

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
toonc="${TOONC:-}"
if [[ -z "$toonc" ]]; then
  if command -v toonc >/dev/null 2>&1; then toonc="toonc"; else toonc="$here/../build/toonc"; fi
fi
if ! command -v "$toonc" >/dev/null 2>&1; then
  echo "asset_build.sh: toonc not found (set TOONC=/path/to/toonc)" >&2
  exit 5
fi

report="$(mktemp)"
trap 'rm -f "$report"' EXIT

# --json: the report comes on stdout, and nothing on stderr except command-line errors.
set +e
"$toonc" --json build "$@" -o "$out_dir" >"$report"
code=$?
set -e

if [[ $code -ne 0 ]]; then
  case $code in
    1) what="could not write the outputs (I/O error)" ;;
    2) what="bad command line (see the message above)" ;;
    3) what="a preset has errors" ;;
    4) what="an emitted shader failed validation (a toonc bug: report it with the preset)" ;;
    *) what="unexpected failure" ;;
  esac
  echo "asset_build.sh: toonc exited $code: $what" >&2
  # Usage errors leave stdout empty; otherwise print the report's diagnostics as file:line:col.
  if [[ -s "$report" ]]; then
    python3 - "$report" >&2 <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
if "error" in report:
    print("  " + report["error"])
for p in report["presets"]:
    for d in p["diagnostics"]:
        where = d["file"] + (f":{d['line']}:{d['col']}" if d["line"] else "")
        print(f"  {where}: {d['severity']}: {d['message']}")
PY
  fi
  exit $code
fi

python3 - "$report" <<'PY'
import json, os, sys

report = json.load(open(sys.argv[1]))
for p in report["presets"]:
    folder = p["output"]
    manifest = json.load(open(os.path.join(folder, "manifest.json")))
    print(f"{manifest['preset']['name']}  ->  {folder}/  (toonc {manifest['toonc_version']}, "
          f"manifest v{manifest['manifest_version']})")
    print("  features: " + ", ".join(manifest["features"]))
    for note in manifest["notes"]:
        print("  note: " + note)

    glsl = [f for f in manifest["files"] if f["language"] == "glsl"]
    if not glsl:
        print("  (no GLSL files: built without --target glsl)")
    for f in glsl:
        print(f"  {f['path']}  [{f['pass']} {f['stage']}]")
        for r in f["reflection"]["resources"]:
            size = f", {r['size']} bytes" if "size" in r else ""
            print(f"    set {r['set']} binding {r['binding']}: {r['name']} ({r['kind']}{size})")

    # What the host fills in: the material blocks' defaults (linear for colors) ...
    for u in manifest["uniforms"]:
        value = [round(c, 4) for c in u["default_linear"]] if u["type"] == "color" else u["default"]
        print(f"  uniform {u['block']}.{u['name']} = {value}")
    # ... and the textures: files toonc wrote, or ones the host supplies (the shadow map).
    for t in manifest["textures"]:
        if "file" in t:
            png = os.path.join(folder, t["file"])
            state = "" if os.path.exists(png) else "  (not written: no glsl/hlsl target)"
            print(f"  texture {t['name']}: binding {t['binding']}, sampler {t['sampler_binding']}, "
                  f"{t['width']}x{t['height']} from {png}{state}")
        else:
            print(f"  texture {t['name']}: binding {t['binding']}, sampler {t['sampler_binding']}, "
                  f"supplied by the {t['supplied_by']}")
PY
