// manifest.json: the machine-readable record of one preset's build (docs/output-contract.md).
// Scripts and CI read it: files with language/pass/stage/entry, features, uniforms with
// defaults and ranges, textures, bindings and per-file validation results.
#pragma once

#include <string>

namespace toonc {

struct BuildResult;

std::string make_manifest(const BuildResult& result, const std::string& preset_source_name);

}  // namespace toonc
