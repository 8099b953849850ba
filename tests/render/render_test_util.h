// Helpers shared by the render tests: one Renderer per test binary (creating a Vulkan device
// costs ~100 ms on lavapipe), hand-written test shaders, and writing failure artifacts.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

#include "render/renderer.h"
#include "style/style_model.h"
#include "validate/glslang_compiler.h"

namespace toonc::testing {

// The shared renderer, or null when this machine has no Vulkan device (then *why is set).
inline render::Renderer* shared_renderer(std::string* why) {
  static std::string error_text;
  static std::unique_ptr<render::Renderer> renderer = [] {
    render::RenderError error;
    auto r = render::Renderer::create("", &error);
    if (!r) error_text = error.message;
    return r;
  }();
  if (!renderer && why) *why = error_text;
  return renderer.get();
}

namespace detail {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path + " (run the tests from the repository root)");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline render::ShaderModuleInput compile(const std::string& path, ShaderStage stage) {
  CompileOutput out = compile_to_spirv(read_text(path), SourceLanguage::Glsl, stage, "main", path);
  if (!out.ok) {
    std::string all;
    for (auto& m : out.messages) all += m + "\n";
    throw std::runtime_error("test shader did not compile: " + all);
  }
  return {out.spirv, reflect_spirv(out.spirv)};
}

inline std::vector<float> linear3(const Color& c) {
  Color l = to_linear(c);
  return {float(l.r), float(l.g), float(l.b)};
}

}  // namespace detail

// A step-mode style that the hand-written shaders in tests/render/shaders/ implement.
inline StyleModel make_mini_style() {
  StyleModel s;
  s.name = "mini";
  s.base_color = {0.9, 0.55, 0.4};
  s.shade_color = {0.3, 0.3, 0.5};
  s.ambient_color = {0.05, 0.05, 0.08};
  s.diffuse.mode = BandMode::Step;
  s.diffuse.threshold = 0.45;
  s.diffuse.feather_px = 1.0;
  s.shadows = ShadowMode::None;
  s.outline.enabled = true;
  s.outline.unit = OutlineUnit::Model;
  s.outline.width = 0.04;
  s.outline.color = {0.05, 0.02, 0.02};
  return s;
}

// A RenderInput from those test shaders (not the emitted ones).
inline render::RenderInput mini_shader_input(const StyleModel& s) {
#ifdef TOONC_SOURCE_DIR
  const std::string dir = std::string(TOONC_SOURCE_DIR) + "/tests/render/shaders/";
#else
  const std::string dir = "tests/render/shaders/";
#endif
  render::RenderInput in;
  render::PassInput& toon = in.passes.emplace_back();
  toon.vertex = detail::compile(dir + "mini_toon.vert", ShaderStage::Vertex);
  toon.fragment = detail::compile(dir + "mini_toon.frag", ShaderStage::Fragment);
  toon.material_block = "ToonMaterial";
  toon.material = {{"base_color", detail::linear3(s.base_color)},
                      {"shade_color", detail::linear3(s.shade_color)},
                      {"ambient_color", detail::linear3(s.ambient_color)},
                      {"band_threshold", {float(s.diffuse.threshold)}},
                      {"band_feather_px", {float(s.diffuse.feather_px)}}};
  if (!s.outline.enabled) return in;
  render::PassInput& outline = in.passes.emplace_back();
  outline.role = render::PassRole::Hull;
  outline.vertex = detail::compile(dir + "mini_outline.vert", ShaderStage::Vertex);
  outline.fragment = detail::compile(dir + "mini_outline.frag", ShaderStage::Fragment);
  outline.material_block = "OutlineMaterial";
  outline.material = {{"outline_color", detail::linear3(s.outline.color)}, {"outline_width", {float(s.outline.width)}}};
  return in;
}

// Where tests write their PNGs: $TOONC_TEST_OUT or /tmp/toonc-render-tests.
inline std::string test_output_dir() {
  const char* env = std::getenv("TOONC_TEST_OUT");
  std::string dir = env && *env ? env : "/tmp/toonc-render-tests";
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace toonc::testing
