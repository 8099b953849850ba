// A full-screen pass on the renderer's device: one triangle (3 vertices, no vertex buffer) with
// the given shaders into an RGBA32F target of the given size, read back as linear floats. Its
// textures and uniform blocks are bound by the names the shaders' reflection declares; a name
// the caller did not supply is an error, never a silent default. Used by the edge pass.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "render/renderer.h"

namespace toonc::render {

enum class ScreenTextureFormat { Rgba32Float, Rgba8Unorm, Depth32Float };

struct ScreenTexture {
  ScreenTextureFormat format = ScreenTextureFormat::Rgba32Float;
  const std::vector<float>* texels = nullptr;  // RGBA per pixel (Depth32Float: one value per pixel)
};

struct ScreenPass {
  int width = 0, height = 0;
  ShaderModuleInput vertex, fragment;
  std::map<std::string, ScreenTexture> textures;  // by the shader's variable name
  // Fills a uniform block (zeroed, `size` bytes) the shaders declare; false with *error set when
  // it cannot (e.g. an unknown block).
  std::function<bool(const ResourceBinding& block, uint8_t* data, RenderError* error)> fill_block;
};

// Runs the pass; *rgba gets width * height * 4 linear floats, top row first.
bool run_screen_pass(Renderer& renderer, const ScreenPass& pass, std::vector<float>* rgba, double* gpu_ms,
                     RenderError* error);

}  // namespace toonc::render
