// Writes built presets to disk all-or-nothing: every preset's files go to a temporary folder
// beside the destination first; only when all are written does each replace `DIR/<name>/` by a
// rename. A failure leaves earlier outputs untouched and removes what it wrote.
#pragma once

#include <string>
#include <vector>

#include "pipeline/pipeline.h"

namespace toonc {

// Returns an empty string on success, else a message saying what failed.
std::string write_outputs(const std::vector<const BuildResult*>& results, const std::string& out_dir);

// Every file write_outputs() writes for `r`, relative to `DIR/<r.folder>/`, in writing order.
std::vector<std::string> output_files(const BuildResult& r);

}  // namespace toonc
