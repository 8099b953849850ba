// Renders jobs (godot_project.h) in the real Godot 4.6 engine: writes toonc's project as a
// resource pack, boots the web export once in headless Chromium on that pack (the harness's
// godot-render, tools/godot-check), and reads back each job's frame as Godot's own viewport
// pixels (Image.get_data() of the SubViewport's texture after kFramesBeforeReadback frames, not
// a page screenshot). Godot's errors while a job loads or draws are mapped to the emitted file
// they name ("res://<preset>/godot/toon_material.tres:3" -> "<preset>/godot/toon_material.tres:3:1").
#pragma once

#include <string>
#include <vector>

#include "diag/diagnostics.h"
#include "godot_engine/godot_engine.h"
#include "godot_render/godot_project.h"
#include "image/image.h"

namespace toonc::godot_render {

struct GodotFrame {
  std::string id;
  bool rendered = false;                // a frame came back
  ImageRGBA8 image;                     // sRGB-encoded, rows top to bottom
  std::vector<Diagnostic> diagnostics;  // Godot's errors and warnings during this job
  bool has_errors() const;
};

struct GodotRenderRun {
  bool booted = false;               // Godot started and the runner finished every job
  bool environment_missing = false;  // `error` is about a missing or broken environment
  std::string error;                 // why there are no (or not all) results
  std::string engine_version;        // "Godot Engine v4.6.stable.official..."
  std::string renderer;              // Godot's "OpenGL API ... - Compatibility - ..." line
  std::string webgl;                 // the WebGL renderer string (ANGLE / SwiftShader)
  int startup_ms = 0;                // Chromium start + engine boot, as the harness measured it
  int wall_ms = 0;                   // the whole subprocess
  size_t pack_bytes = 0;
  std::vector<Diagnostic> boot_diagnostics;  // Godot's errors before the first job
  std::vector<GodotFrame> frames;    // one per job, in job order
};

// Parses godot-render's JSON (pure; the unit tests feed it recorded output).
GodotRenderRun parse_render_output(const std::string& json_text, const std::vector<GodotRenderJob>& jobs);

// Writes <work_dir>/toonc_render.pck and runs it. `timeout_s` 0: 120 s + 10 s per job.
GodotRenderRun render_in_godot(const godot_engine::EngineLocation& engine, const std::vector<GodotRenderJob>& jobs,
                               const ProjectOptions& options, const std::string& work_dir, int timeout_s = 0);

// Godot's message text -> a diagnostic at the pack file it names, or at `fallback` (the job's
// material) when it names none. Exposed for tests.
Diagnostic map_godot_message(Severity severity, const std::string& message, const std::string& at_line,
                             const std::string& fallback);

// A message about a file the pack does not hold (a broken ext_resource path) is moved to the
// line of the .tres / .tscn that refers to it: "x/godot/toon_material.tres:3:1".
void attribute_missing_files(GodotFrame* frame, const GodotRenderJob& job);

std::string base64_decode(const std::string& text, bool* ok);

}  // namespace toonc::godot_render
