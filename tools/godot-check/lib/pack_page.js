'use strict';
// In-page side of godot-render: boots the Godot 4.6 web export with toonc's own resource pack
// (served as /main.pck) instead of the export's index.pck, and records every line Godot prints.
// The pack's main scene (toonc's runner.gd) renders its jobs into SubViewports and prints each
// frame's pixels; the Node driver (render_driver.js) reads them from window.__gr.log.
(function () {
  const t0 = performance.now();
  const log = [];
  const gr = { log, done: false, bootError: null, startedAt: null, exitCode: null };
  window.__gr = gr;
  // Keep in sync with render_driver.js: the runner's last line.
  const DONE = 'TOONC-DONE';
  function push(kind, args) {
    const text = Array.prototype.map.call(args, (a) => String(a)).join(' ');
    log.push({ t: Math.round(performance.now() - t0), kind, text });
    if (kind === 'print' && text === DONE) gr.done = true;
  }
  if (typeof Engine === 'undefined') {
    gr.bootError = 'Engine not defined: index.js did not load';
    return;
  }
  // The export's own configuration (as lib/harness.js), with our pack as the main pack.
  const config = {
    args: ['--audio-driver', 'Dummy'],
    canvas: document.getElementById('godot-canvas'),
    canvasResizePolicy: 0,
    executable: 'index',
    mainPack: 'main.pck',
    experimentalVK: false,
    focusCanvas: false,
    gdextensionLibs: [],
    ensureCrossOriginIsolationHeaders: true,
    emscriptenPoolSize: 8,
    godotPoolSize: 4,
    onPrint: function () { push('print', arguments); },
    onPrintError: function () { push('printerr', arguments); },
    onExit: function (code) { gr.exitCode = code; push('exit', ['exit code ' + code]); },
  };
  window.addEventListener('error', (e) => { push('pageerror', [e.message]); });
  const engine = new Engine(config);
  engine.startGame(config).then(() => {
    gr.startedAt = Math.round(performance.now() - t0);
    push('event', ['startGame resolved']);
  }).catch((err) => {
    gr.bootError = 'startGame failed: ' + (err && err.message ? err.message : String(err));
    push('event', [gr.bootError]);
  });
})();
