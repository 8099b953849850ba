'use strict';
// What wgsl-check and wgsl-render share: their command line, and a page of ours in headless
// Chromium with WebGPU on SwiftShader, whose `window[api].open()` gives the device or says why
// there is none. WebGPU unavailable is a loud failure (exit 3), never a skip.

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

// `[--json] [--timeout-ms N] [--without-webgpu] input...`; null on a usage error.
function parseArgs(argv) {
  const o = { inputs: [], json: false, timeoutMs: 120000, chromiumArgs: WEBGPU_ARGS };
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--json') o.json = true;
    else if (argv[i] === '--timeout-ms') o.timeoutMs = Number(argv[++i]);
    // For the tests that prove a browser without WebGPU fails (exit 3) instead of skipping.
    else if (argv[i] === '--without-webgpu') o.chromiumArgs = WEBGPU_ARGS.slice(0, -3).concat(['--disable-webgpu']);
    else if (argv[i].startsWith('--')) return null;
    else o.inputs.push(argv[i]);
  }
  return o.inputs.length ? o : null;
}

// Serves `routes` (the page at `pagePath`), opens it, calls window[api].open() and then
// `body(page, out)` with `out` printing one JSON line; returns body's exit code, or 3 without
// WebGPU (a {"boot": {"ok": false}} line with --json, else a message on stderr).
async function withWebGpuPage({ name, api, pagePath, routes, options }, body) {
  const out = (o) => process.stdout.write(JSON.stringify(o) + '\n');
  const t0 = Date.now();
  const srv = await startServer({ extraRoutes: routes });
  const { chromium } = require('playwright-core');
  const args = options.chromiumArgs;
  let browser;
  try {
    browser = await chromium.launch({ executablePath: findChromium(), headless: true, args, timeout: 60000 });
    const page = await browser.newPage();
    page.setDefaultTimeout(options.timeoutMs);
    await page.goto(srv.url + pagePath.replace(/^\//, ''), { waitUntil: 'load' });
    const open = await page.evaluate((a) => window[a].open(), api);
    if (open.error) {
      const msg = 'WebGPU unavailable: ' + open.error + ' (Chromium flags: ' + args.filter((a) => /webgpu/i.test(a)).join(' ') + ')';
      if (options.json) out({ boot: { ok: false, error: msg } });
      else process.stderr.write(`${name}: error: ${msg}\n`);
      return 3;
    }
    if (options.json) out({ boot: { ok: true, adapter: open.adapter, ms: Date.now() - t0 } });
    return await body(page, out);
  } finally {
    if (browser) await browser.close().catch(() => {});
    await srv.close();
  }
}

module.exports = { WEBGPU_ARGS, parseArgs, withWebGpuPage };
