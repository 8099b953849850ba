'use strict';
// wgsl-check: compiles WGSL files with Tint, the shader compiler of Chromium's WebGPU (Dawn),
// headless, on SwiftShader's Vulkan. One browser boot for all files. For each file it prints
// Tint's own messages with their line and column in the file, and the validation errors of
// the render pipelines it makes from the file's entry points (each `<x>_fs` with the one `<x>_vs`
// of its pass). WebGPU unavailable is a loud failure (exit 3), never a skip.

const fs = require('node:fs');
const path = require('node:path');
const { parseArgs, withWebGpuPage } = require('./webgpu_page');

// The render pipelines of one module: every fragment entry with the module's vertex entry.
function pipelinesOf(code) {
  const vertex = [...code.matchAll(/@vertex\s+fn\s+(\w+)\s*\(([\s\S]*?)\)\s*->/g)];  // name, parameters
  const fragments = [...code.matchAll(/@fragment\s+fn\s+(\w+)\s*\(/g)].map((m) => m[1]);
  if (vertex.length !== 1) return [];
  // The attributes the vertex entry reads, each at its location (0, 1 and, e.g., 5 for a smoothed
  // outline: not always 0..n-1) in the vertex format of its declared type (vec2f: float32x2).
  const vertexInputs = [...vertex[0][2].matchAll(/@location\((\d+)\)\s*\w+\s*:\s*(f32|vec([234])(?:f|<f32>))/g)].map((m) => ({
    location: Number(m[1]), components: m[3] ? Number(m[3]) : 1,
  }));
  return fragments.map((f) => ({ vertex: vertex[0][1], fragment: f, vertexInputs }));
}

function usage() {
  return 'usage: wgsl-check [--json] [--timeout-ms N] [--without-webgpu] file.wgsl [file.wgsl ...]\n';
}

async function main(argv) {
  const options = parseArgs(argv);
  if (!options) { process.stderr.write(usage()); return 2; }
  const routes = { '/wgsl.html': path.join(__dirname, 'wgsl_page.html') };
  return withWebGpuPage({ name: 'wgsl-check', api: 'wgslCheck', pagePath: '/wgsl.html', routes, options }, async (page, out) => {
    let failed = false;
    for (const file of options.inputs) {
      const t1 = Date.now();
      const code = fs.readFileSync(file, 'utf8');
      const r = await page.evaluate(([c, p]) => window.wgslCheck.check(c, p), [code, pipelinesOf(code)]);
      const bad = r.messages.some((m) => m.type === 'error' || m.type === 'warning') || r.pipelineErrors.length > 0;
      failed = failed || bad;
      if (options.json) {
        out({ file, ok: !bad, ms: Date.now() - t1, messages: r.messages, pipeline_errors: r.pipelineErrors });
      } else {
        process.stdout.write((bad ? 'ERROR ' : 'OK ') + file + '\n');
        for (const m of r.messages) process.stdout.write(`${file}:${m.line}:${m.col}: ${m.type}: ${m.message}\n`);
        for (const e of r.pipelineErrors) process.stdout.write(`${file}: error: pipeline ${e.vertex} + ${e.fragment}: ${e.message}\n`);
      }
    }
    return failed ? 1 : 0;
  });
}

module.exports = { main, pipelinesOf };
