// Frame packages (wgsl_render/frame_package.h) drawn by Chromium's WebGPU (Dawn, headless, on
// SwiftShader), all in one browser boot: the node harness tools/godot-check/wgsl-render, which
// builds the buffers, textures and bind groups of each package by binding number, draws its
// passes, and reads the rgba8unorm-srgb target back. WebGPU unavailable is a loud failure
// (EnvironmentMissing), never a skipped render.
#pragma once

#include <string>
#include <vector>

#include "godot_engine/godot_engine.h"
#include "image/image.h"
#include "render/edges_pass.h"
#include "render/renderer.h"
#include "wgsl_render/frame_package.h"

namespace toonc::wgsl_render {

struct WebGpuFrame {
  ImageRGBA8 image;   // sRGB-encoded, as the lavapipe render's (with the edge pass: its picture)
  std::vector<float> linear;  // the float target's RGBA, as the shaders wrote it (`image` encodes it)
  double gpu_ms = 0;  // submit to readback in the page (SwiftShader: CPU rasterization)
  // A package with the edge pass: what render_gbuffer and render_edges give on Vulkan, read
  // back from WebGPU, and the scene without its lines (the G-buffer color, sRGB-encoded here).
  bool has_edges = false;
  render::GBuffer gbuffer;
  render::EdgesOutput edges;
  ImageRGBA8 toon_image;
};

struct WebGpuRun {
  std::string adapter;     // e.g. "google swiftshader"
  int boot_ms = 0, wall_ms = 0;
  std::vector<WebGpuFrame> frames;  // one per package, in order
};

// Writes the packages to `work_dir` and runs `node <harness>/wgsl-render --json ...` (at most
// `timeout_s` seconds). False with *error set unless every frame came back.
bool render_frames(const godot_engine::EngineLocation& engine, const std::vector<FramePackage>& packages,
                   const std::string& work_dir, int timeout_s, WebGpuRun* out, render::RenderError* error);

// The default time for `frames` packages: the browser boot plus each frame's draw on SwiftShader.
int default_timeout_s(size_t frames);

// One built preset (GLSL and WGSL targets) on `scene`: packaged and drawn in one boot, with its
// edge pass when the plan has one.
bool render_preset(const godot_engine::EngineLocation& engine, const BuildResult& build, const render::Scene& scene,
                   const render::RenderOptions& options, const std::string& work_dir, WebGpuFrame* out,
                   std::string* adapter, render::RenderError* error);

}  // namespace toonc::wgsl_render
