'use strict';
// wgsl-render: draws frame packages written by toonc (lib/wgsl_render/frame_package.h) with
// Chromium's WebGPU on SwiftShader, one browser boot for all of them. For `frame.json` it serves
// `frame.bin` (the bytes the package's ranges point into) and writes `frame.rgba` (the
// rgba8unorm-srgb target, width x height x 4 bytes, rows top first), or for a package with the
// edge pass the G-buffer and the edge outputs as raw texels (floats little-endian). WebGPU unavailable is a
// loud failure (exit 3), never a skip.

const fs = require('node:fs');
const path = require('node:path');
const { parseArgs, withWebGpuPage } = require('./webgpu_page');

function usage() {
  return 'usage: wgsl-render [--json] [--timeout-ms N] [--without-webgpu] frame.json [frame.json ...]\n';
}

async function main(argv) {
  const options = parseArgs(argv);
  if (!options) { process.stderr.write(usage()); return 2; }
  const frames = options.inputs;
  // Each frame's blob is served at /frame<i>.bin; the page fetches it as an ArrayBuffer.
  const routes = { '/wgsl_render.html': path.join(__dirname, 'wgsl_render_page.html') };
  frames.forEach((f, i) => { routes[`/frame${i}.bin`] = f.replace(/\.json$/, '.bin'); });
  const page = { name: 'wgsl-render', api: 'wgslRender', pagePath: '/wgsl_render.html', routes, options };
  return withWebGpuPage(page, async (browserPage, out) => {
    let failed = false;
    for (let i = 0; i < frames.length; ++i) {
      const frame = frames[i];
      const pkg = JSON.parse(fs.readFileSync(frame, 'utf8'));
      const r = await browserPage.evaluate(([p, url]) => window.wgslRender.render(p, url), [pkg, `/frame${i}.bin`]);
      if (r.error) {
        failed = true;
        if (options.json) out({ frame, ok: false, error: r.error });
        else process.stderr.write(`${frame}: error: ${r.error}\n`);
        continue;
      }
      // Each output beside the package: frame.rgba (the picture), frame.color.f32 (the float
      // target), or with the edge pass the G-buffer and both edge outputs (frame.color.f32,
      // .normal.rgba, .depth.f32, .edges_first.f32, .edges.f32).
      const written = Object.entries(r.outputs).map(([name, base64]) => {
        const target = frame.replace(/\.json$/, '.' + name);
        fs.writeFileSync(target, Buffer.from(base64, 'base64'));
        return target;
      });
      if (options.json) out({ frame, ok: true, ms: r.ms, outputs: Object.keys(r.outputs) });
      else process.stdout.write(`OK ${frame} -> ${written.join(', ')} (${r.ms.toFixed(1)} ms)\n`);
    }
    return failed ? 1 : 0;
  });
}

module.exports = { main };
