// This file must NOT compile: it is built as part of the emit layer (tests/CMakeLists.txt,
// layering.upward_include_fails), and emit sits below pipeline (lib/CMakeLists.txt), so the
// pipeline's headers are not on its include path. The test passes when the compiler says so.
#include "pipeline/pipeline.h"
