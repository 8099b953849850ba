// `toonc check --against DIR`: are the outputs committed in DIR what toonc builds now? Each
// difference is a diagnostic at the committed file (and the first line that differs), so CI
// shows it like any other error:
//  - stale-output: the file differs and so does the committed manifest.json (the preset, its
//    inputs or toonc changed since it was built: rebuild and commit);
//  - hand-edited-output: the file differs but the manifest matches (same inputs: someone edited
//    the generated file);
//  - missing-output: toonc builds a file DIR lacks; extra-output: DIR/<folder>/ holds a file toonc
//    does not build, or DIR holds a toonc output folder (one with a manifest.json) no preset given builds.
#pragma once

#include <string>
#include <vector>

#include "pipeline/pipeline.h"

namespace toonc::cli {

// Compares DIR with every built result; appends the differences to *diags and returns how many.
int compare_with_committed(const std::vector<const BuildResult*>& results, const std::string& dir, Diagnostics* diags);

}  // namespace toonc::cli
