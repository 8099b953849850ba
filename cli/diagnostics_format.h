// Diagnostics for machines: SARIF 2.1.0 (`--diagnostics-format sarif`, for code-scanning
// dashboards) and the end positions both it and --json give. The text form stays
// Diagnostics::format(); the --json report is preset_runs.cpp's.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "diag/diagnostics.h"

namespace toonc::cli {

// Where the token a diagnostic points at ends (the column after its last character), found by
// reading d.file: a JSON string or number, or a word. {0, 0} when unknown (no position, the
// file is not on disk, e.g. an emitted file `check` never wrote).
SourcePos diagnostic_end(const Diagnostic& d);

// One SARIF 2.1.0 log with one run of toonc: every diagnostic as a result (ruleId, level,
// message, location with start and end), the rules it used, and the invocation's exit code.
// `failure` (a bad command line, an output that could not be written, a missing engine) becomes
// a tool execution notification and makes the run unsuccessful.
std::string sarif_log(const std::vector<Diagnostic>& diagnostics, int exit_code, const std::string& failure = "");

}  // namespace toonc::cli
