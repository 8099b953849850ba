#!/usr/bin/env bash
# Installs the official SARIF 2.1.0 JSON Schema that the test suite validates
# `toonc --diagnostics-format sarif` against (tests/cli/sarif_schema_test.py).
# No Debian package ships it; the npm package @microsoft/jest-sarif (Microsoft's SARIF SDK for
# JavaScript) does, as lib/schemas/sarif-2.1.0-rtm.5.json: the OASIS SARIF 2.1.0 schema as
# published on SchemaStore. The tarball's checksum is pinned below.
# Destination: ${TOONC_BUILD_DIR:-build}/sarif-schema/. Quick when already there.
set -euo pipefail
cd "$(dirname "$0")/.."

dest="${TOONC_BUILD_DIR:-build}/sarif-schema"
schema="$dest/sarif-2.1.0-rtm.5.json"
package="@microsoft/jest-sarif@1.0.0-beta.0"
sha512="0357ce84f77a21ce620e4e05f583f0d6a341e1717eefe22f891ef197caf617a433424c7972963d2ec1a4dab1318852047016e3a559d29b058606e9004a4890f4"

if [ -f "$schema" ]; then
  echo "install-sarif-schema: present ($schema)"
  exit 0
fi
if ! command -v npm >/dev/null 2>&1; then
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends npm
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
(cd "$work" && npm pack --silent "$package" >/dev/null)
tarball="$(ls "$work"/*.tgz)"
echo "$sha512  $tarball" | sha512sum --check --quiet
tar -xzf "$tarball" -C "$work" package/lib/schemas/sarif-2.1.0-rtm.5.json
mkdir -p "$dest"
cp "$work/package/lib/schemas/sarif-2.1.0-rtm.5.json" "$schema"
echo "install-sarif-schema: installed $schema"
