// Parses and checks one rendered piece of the shading library (templates/common/*.glsl after its
// {{#feature}} sections are resolved). Accepts only the subset every target can print: functions
// with in / out / inout parameters, locals, assignments, if / else, counted for loops, return,
// the operators of arithmetic, comparison and logic, the ternary, swizzles, indexing, the type
// constructors, the intrinsics of library_symbols.h, the hooks and the plan's uniforms. Types are
// checked strictly (no implicit int -> float: Godot and WGSL have none). Anything else throws a
// LibraryError `templates/common/<file>:line:col: error: ...` at the library's own line.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "shading_lang/library_symbols.h"
#include "shading_lang/library_tree.h"

namespace toonc::shading {

struct LibraryError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct LibrarySource {
  std::string file;      // e.g. "templates/common/edge_math.glsl", for messages
  std::string original;  // the template as written (the positions messages give are in it)
  std::string text;      // the template rendered for one plan: what is parsed
  // For each character of `text`, its offset in `original` (from render_template); empty when
  // text is the original itself.
  std::vector<size_t> origin;
};

// `earlier`: the pieces printed above this one in the same shader, whose functions it may call.
Library parse_library(const LibrarySource& source, const std::vector<Global>& globals,
                      const std::vector<const Library*>& earlier = {});

}  // namespace toonc::shading
