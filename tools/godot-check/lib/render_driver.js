'use strict';
// godot-render: boots the Godot 4.6 web export in headless Chromium with a resource pack that
// toonc wrote (project.godot, its runner scene, the emitted materials) and returns everything
// Godot printed until the runner's last line. The frames come back as printed lines
// (TOONC-FRAME ..., the viewport's pixels read by Godot itself), so nothing here looks at the
// page: no screenshot, no compositor.

const fs = require('node:fs');
const path = require('node:path');
const { startServer } = require('./server');
const { CHROMIUM_ARGS, findChromium } = require('./driver');

function now() {
  return Number(process.hrtime.bigint() / 1000000n);
}

/**
 * Runs one pack. opts: { pack, chromium, timeoutMs, verbose }.
 * Resolves to { booted, done, bootError, timedOut, log, timings, webgl }.
 */
async function runPack(opts) {
  const t0 = now();
  const pack = path.resolve(opts.pack);
  if (!fs.existsSync(pack)) throw new Error(`no pack at ${pack}`);
  const srv = await startServer({
    extraRoutes: {
      '/': path.join(__dirname, 'pack_page.html'),
      '/pack_page.js': path.join(__dirname, 'pack_page.js'),
      '/main.pck': pack,
    },
  });
  const { chromium } = require('playwright-core');
  let browser = null;
  const consoleErrors = [];
  try {
    browser = await chromium.launch({
      executablePath: opts.chromium || findChromium(),
      headless: true,
      args: CHROMIUM_ARGS,
      timeout: 60000,
    });
    const tBrowser = now();
    const page = await browser.newPage({ viewport: { width: 64, height: 64 } });
    page.on('pageerror', (e) => consoleErrors.push('page error: ' + e.message));
    page.on('console', (m) => {
      if (m.type() === 'error') consoleErrors.push(m.text());
      if (opts.verbose) process.stderr.write(`[godot-render] console.${m.type()}: ${m.text().slice(0, 300)}\n`);
    });
    await page.goto(srv.url, { waitUntil: 'load', timeout: 60000 });
    const timeoutMs = opts.timeoutMs || 120000;
    let timedOut = false;
    try {
      await page.waitForFunction(() => window.__gr && (window.__gr.done || window.__gr.bootError || window.__gr.exitCode !== null),
        null, { timeout: timeoutMs, polling: 100 });
    } catch (e) {
      timedOut = true;
    }
    const st = await page.evaluate(() => ({
      done: window.__gr.done,
      bootError: window.__gr.bootError,
      startedAt: window.__gr.startedAt,
      log: window.__gr.log,
      webgl: (() => {
        try {
          const gl = document.createElement('canvas').getContext('webgl2');
          if (!gl) return null;
          const d = gl.getExtension('WEBGL_debug_renderer_info');
          return d ? gl.getParameter(d.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
        } catch (e) { return null; }
      })(),
    }));
    return {
      booted: st.startedAt !== null && !st.bootError,
      done: st.done,
      bootError: st.bootError,
      timedOut,
      consoleErrors,
      log: st.log,
      webgl: st.webgl,
      timings: { browserMs: tBrowser - t0, startGameMs: st.startedAt, totalMs: now() - t0 },
    };
  } finally {
    if (browser) await Promise.race([browser.close().catch(() => {}), new Promise((r) => setTimeout(r, 5000).unref())]);
    await srv.close().catch(() => {});
  }
}

module.exports = { runPack };
