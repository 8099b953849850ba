// What a build system needs to re-run toonc exactly when it must: every file a preset's build
// read (the preset, the hatch PNG it names, the scene), written as a Make-syntax depfile (the
// form `glslc -MD -MF` and `slangc -depfile` write; Ninja and CMake's DEPFILE read it).
#pragma once

#include <string>
#include <vector>

#include "pipeline/pipeline.h"

namespace toonc {

// The files `r`'s build read, as paths relative to the working directory (or absolute), in a
// stable order: the preset, then the hatch texture when the preset names its own PNG, then the
// scene file when there is one.
std::vector<std::string> build_inputs(const BuildResult& r, const std::string& preset_path);

// `target target ...: input input ...` with Make's escaping (space, `#`, `$`), one
// backslash-continued line per path so a diff of two depfiles reads well.
std::string make_depfile(const std::vector<std::string>& targets, const std::vector<std::string>& inputs);

}  // namespace toonc
