// Runs independent pieces of work on a few threads: `toonc -j N` (presets, shader stages) and
// the hatch texture's rows. Results are written by index, so the output never depends on which
// thread ran what: a build is byte-identical at any -j.
#pragma once

#include <cstddef>
#include <functional>

namespace toonc {

// The -j a command gets when none is asked for: the machine's cores (at least 1).
int default_jobs();

// The process-wide -j that parallel_for uses when `jobs` is 0 (set once by the CLI).
void set_default_jobs(int jobs);

// The -j parallel_for runs at when given 0: set_default_jobs's, else default_jobs().
int process_jobs();

// Calls body(i) for every i in [0, n), on up to `jobs` threads (0: the process-wide -j),
// the caller being one of them; returns when all are done. A parallel_for inside another runs
// inline on its thread, so nesting never oversubscribes. The first exception a body throws is
// rethrown here after every thread stopped.
void parallel_for(size_t n, const std::function<void(size_t)>& body, int jobs = 0);

}  // namespace toonc
