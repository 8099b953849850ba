'use strict';
// wgsl-check: compiles WGSL files with Tint, the shader compiler of Chromium's WebGPU (Dawn),
// headless, on SwiftShader's Vulkan. One browser boot for all files. For each file it prints
// Tint's own messages with their line and column in the file, and the validation errors of
// the render pipelines it makes from the file's entry points (each `<x>_fs` with the one `<x>_vs`
// of its pass). WebGPU unavailable is a loud failure (exit 3), never a skip.

const fs = require('node:fs');
const path = require('node:path');
const { startServer } = require('./server');
const { findChromium } = require('./driver');

const WEBGPU_ARGS = [
  '--no-sandbox',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--enable-unsafe-webgpu',
  '--enable-features=Vulkan,WebGPU',
  '--use-webgpu-adapter=swiftshader',
];

// The render pipelines of one module: every fragment entry with the module's vertex entry.
function pipelinesOf(code) {
  const vertex = [...code.matchAll(/@vertex\s+fn\s+(\w+)\s*\(([\s\S]*?)\)\s*->/g)];  // name, parameters
  const fragments = [...code.matchAll(/@fragment\s+fn\s+(\w+)\s*\(/g)].map((m) => m[1]);
  if (vertex.length !== 1) return [];
  const vertexInputs = (vertex[0][2].match(/@location\(/g) || []).length;
  return fragments.map((f) => ({ vertex: vertex[0][1], fragment: f, vertexInputs }));
}

function usage() {
  return 'usage: wgsl-check [--json] [--timeout-ms N] [--without-webgpu] file.wgsl [file.wgsl ...]\n';
}

async function main(argv) {
  const files = [];
  let json = false;
  let timeoutMs = 120000;
  // For the test that proves a browser without WebGPU fails the check (exit 3) instead of skipping.
  let args = WEBGPU_ARGS;
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--json') json = true;
    else if (argv[i] === '--timeout-ms') timeoutMs = Number(argv[++i]);
    else if (argv[i] === '--without-webgpu') args = WEBGPU_ARGS.slice(0, -3).concat(['--disable-webgpu']);
    else if (argv[i].startsWith('--')) { process.stderr.write(usage()); return 2; }
    else files.push(argv[i]);
  }
  if (!files.length) { process.stderr.write(usage()); return 2; }
  const out = (o) => process.stdout.write(JSON.stringify(o) + '\n');
  const t0 = Date.now();
  const srv = await startServer({ extraRoutes: { '/wgsl.html': path.join(__dirname, 'wgsl_page.html') } });
  const { chromium } = require('playwright-core');
  let browser;
  try {
    browser = await chromium.launch({ executablePath: findChromium(), headless: true, args, timeout: 60000 });
    const page = await browser.newPage();
    page.setDefaultTimeout(timeoutMs);
    await page.goto(srv.url + 'wgsl.html', { waitUntil: 'load' });
    const open = await page.evaluate(() => window.wgslCheck.open());
    if (open.error) {
      const msg = 'WebGPU unavailable: ' + open.error + ' (Chromium flags: ' + args.filter((a) => /webgpu/i.test(a)).join(' ') + ')';
      if (json) out({ boot: { ok: false, error: msg } });
      else process.stderr.write('wgsl-check: error: ' + msg + '\n');
      return 3;
    }
    if (json) out({ boot: { ok: true, adapter: open.adapter, ms: Date.now() - t0 } });
    let failed = false;
    for (const file of files) {
      const t1 = Date.now();
      const code = fs.readFileSync(file, 'utf8');
      const r = await page.evaluate(([c, p]) => window.wgslCheck.check(c, p), [code, pipelinesOf(code)]);
      const bad = r.messages.some((m) => m.type === 'error' || m.type === 'warning') || r.pipelineErrors.length > 0;
      failed = failed || bad;
      if (json) {
        out({ file, ok: !bad, ms: Date.now() - t1, messages: r.messages, pipeline_errors: r.pipelineErrors });
      } else {
        process.stdout.write((bad ? 'ERROR ' : 'OK ') + file + '\n');
        for (const m of r.messages) process.stdout.write(`${file}:${m.line}:${m.col}: ${m.type}: ${m.message}\n`);
        for (const e of r.pipelineErrors) process.stdout.write(`${file}: error: pipeline ${e.vertex} + ${e.fragment}: ${e.message}\n`);
      }
    }
    return failed ? 1 : 0;
  } finally {
    if (browser) await browser.close().catch(() => {});
    await srv.close();
  }
}

module.exports = { main, pipelinesOf };
