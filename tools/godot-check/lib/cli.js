'use strict';
// Command-line front end of godot-check (the executable ../godot-check runs main()).

const fs = require('node:fs');
const path = require('node:path');
const { GodotChecker } = require('./driver');

const USAGE = `usage: godot-check [options] file1.gdshader [file2.gdshader ...]
       godot-check [options] --jobs jobs.json

Boots Godot 4.6 once (headless Chromium, compatibility/WebGL2 renderer) and
compiles each file. Prints "OK file" or "ERROR file: <Godot's messages>".
Exit status: 0 all compiled, 1 at least one ERROR, 2 usage or boot failure.

options:
  --screenshot out.png   save a 512x512 PNG of the shader on the preview mesh;
                         with several files: out-<file stem>.png next to out.png
  --param name=value     set a uniform after loading (repeatable). value: number,
                         true/false, 1,0,0 or [1,0,0] (2 -> vec2, 3 -> vec3,
                         4 -> Color), @image.png for a sampler2D, or JSON such as
                         {"type":"noise","seed":1} / {"type":"gradient1d",...}
  --display MODE         Circle (sphere, default), Plane, or Skybox (sky shaders)
  --json                 one JSON object per file on stdout instead of text
  --verbose              also print everything Godot printed for each file
  --timing               print boot and per-file timings on stderr
  --timeout seconds      per-file wait for Godot's answer (default 10); a page that
                         then draws no frame for 20 s more is killed and restarted
  --jobs jobs.json       check the files listed in jobs.json, each with its own
                         parameters and screenshot (one engine boot for all):
                         [{"file": "a.gdshader", "params": {"name": "value", ...},
                           "screenshot": "a.png", "display": "Circle"}, ...]
                         values as for --param; files on the command line and the
                         global --param/--screenshot/--display still apply to them
  -h, --help             this text
`;

const NUM = /^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$/;

// The viewer (shader_loader.gd) receives the value as a string and parses it
// itself: "data:image/..." -> texture, JSON {"type":"noise"|"gradient1d"|
// "gradient2d",...} -> procedural texture, JSON array of 2/3/4 numbers ->
// Vector2/Vector3/Color, "true"/"false", numbers. We hand it strings in
// exactly those forms.
function paramValue(s) {
  if (s.startsWith('@')) {
    const file = s.slice(1);
    if (path.extname(file).toLowerCase() !== '.png') {
      // shader_loader.gd takes load_jpg_from_buffer()'s OK (0) for a failure and
      // drops JPEG textures; PNG is the only image format that gets through.
      throw new Error(`--param ${s}: only .png images can be passed (the viewer drops JPEGs)`);
    }
    return `data:image/png;base64,${fs.readFileSync(file).toString('base64')}`;
  }
  const parts = s.split(',').map((x) => x.trim());
  if (parts.length > 1 && parts.every((x) => NUM.test(x))) return JSON.stringify(parts.map(Number));
  return s;
}

function parseArgs(argv) {
  const o = { files: [], params: [], screenshot: null, display: null, json: false, verbose: false, timing: false, timeout: 10, jobs: null };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    const need = () => {
      if (i + 1 >= argv.length) throw new Error(`${a} needs a value`);
      return argv[++i];
    };
    if (a === '-h' || a === '--help') { o.help = true; }
    else if (a === '--screenshot') o.screenshot = need();
    else if (a.startsWith('--screenshot=')) o.screenshot = a.slice(13);
    else if (a === '--param' || a.startsWith('--param=')) {
      const v = a === '--param' ? need() : a.slice(8);
      const eq = v.indexOf('=');
      if (eq <= 0) throw new Error(`--param wants name=value, got "${v}"`);
      o.params.push([v.slice(0, eq), paramValue(v.slice(eq + 1))]);
    }
    else if (a === '--display') o.display = need();
    else if (a.startsWith('--display=')) o.display = a.slice(10);
    else if (a === '--json') o.json = true;
    else if (a === '--verbose' || a === '-v') o.verbose = true;
    else if (a === '--timing') o.timing = true;
    else if (a === '--timeout') o.timeout = Number(need());
    else if (a === '--jobs') o.jobs = need();
    else if (a.startsWith('--jobs=')) o.jobs = a.slice(7);
    else if (a === '--') { o.files.push(...argv.slice(i + 1)); break; }
    else if (a.startsWith('-') && a !== '-') throw new Error(`unknown option ${a}`);
    else o.files.push(a);
  }
  if (o.display && !['Circle', 'Plane', 'Skybox'].includes(o.display)) throw new Error('--display must be Circle, Plane or Skybox');
  if (!(o.timeout > 0)) throw new Error('--timeout must be a positive number of seconds');
  return o;
}

const DISPLAYS = ['Circle', 'Plane', 'Skybox'];

/**
 * Read a --jobs file: a JSON array of {file, params?, screenshot?, display?}.
 * `params` is an object {name: value} or an array of [name, value]; each value
 * is a string (or number/boolean) in the --param forms and goes through
 * paramValue(), so "@x.png" works. Relative paths are relative to the jobs
 * file's folder. Returns [{file, params: [[name, value]], screenshot, display}].
 */
function readJobs(jobsPath, text) {
  const base = path.dirname(path.resolve(jobsPath));
  const rel = (p) => (path.isAbsolute(p) ? p : path.join(base, p));
  let list;
  try {
    list = JSON.parse(text != null ? text : fs.readFileSync(jobsPath, 'utf8'));
  } catch (e) {
    throw new Error(`--jobs ${jobsPath}: ${e.code === 'ENOENT' ? 'no such file' : e.message}`);
  }
  if (!Array.isArray(list)) throw new Error(`--jobs ${jobsPath}: expected a JSON array of jobs`);
  return list.map((j, i) => {
    const where = `--jobs ${jobsPath}: job ${i + 1}`;
    if (!j || typeof j.file !== 'string' || !j.file) throw new Error(`${where}: needs "file"`);
    let pairs = [];
    if (Array.isArray(j.params)) pairs = j.params;
    else if (j.params && typeof j.params === 'object') pairs = Object.entries(j.params);
    else if (j.params != null) throw new Error(`${where}: "params" must be an object or an array of [name, value]`);
    const params = pairs.map(([k, v]) => {
      if (typeof k !== 'string' || !k) throw new Error(`${where}: a parameter has no name`);
      let value = typeof v === 'string' ? v : JSON.stringify(v);
      if (value.startsWith('@')) value = '@' + rel(value.slice(1));
      return [k, paramValue(value)];
    });
    if (j.display != null && !DISPLAYS.includes(j.display)) throw new Error(`${where}: display must be Circle, Plane or Skybox`);
    return {
      file: rel(j.file),
      params,
      screenshot: j.screenshot ? rel(j.screenshot) : null,
      display: j.display || null,
    };
  });
}

function screenshotPath(base, file, index, total, used) {
  if (total === 1) return base;
  const ext = path.extname(base) || '.png';
  const stem = base.slice(0, base.length - path.extname(base).length);
  let name = `${stem}-${path.basename(file).replace(/\.[^.]*$/, '')}${ext}`;
  if (used.has(name)) name = `${stem}-${index + 1}-${path.basename(file).replace(/\.[^.]*$/, '')}${ext}`;
  used.add(name);
  return name;
}

function fmtMs(ms) { return (ms / 1000).toFixed(2) + ' s'; }

function messageLines(m, indent) {
  const out = m.lines.map((l) => indent + l);
  if (m.count > 1 && out.length) out[out.length - 1] += `   [x${m.count}]`;
  return out;
}

function textReport(file, r, verbose) {
  const lines = [];
  if (r.ok) {
    lines.push(`OK ${file}`);
  } else {
    const p = r.primary;
    const where = p.line != null ? `line ${p.line}: ` : '';
    const more = p.kind === 'SHADER ERROR' || !p.detail || !p.detail.length ? '' : ' ' + p.detail.join(' ');
    lines.push(`ERROR ${file}: ${where}${p.message}${more}`);
    // Godot's own stderr lines, verbatim (repeats collapsed), then the marked
    // source line from the listing Godot prints to stdout.
    for (const m of r.errors) {
      if (m.lines && m.lines.length) lines.push(...messageLines(m, '    '));
      else if (m !== p) lines.push(`    ${m.kind}: ${m.message}`);
    }
    if (r.errorLine) lines.push('    ' + r.errorLine);
  }
  for (const w of r.warnings || []) lines.push(...messageLines(w, '    '));
  // Printed while applying --display/--param: shown, but not a compile verdict.
  const setup = (r.setup || []).filter((x) => x.kind !== 'harness');
  if (setup.length) {
    lines.push('    while setting --param/--display, Godot printed (not counted as a compile error):');
    for (const m of setup) lines.push(...messageLines(m, '      '));
    if (setup.some((m) => /_jpeg_turbo_mem_loader_func/.test(m.at || ''))) {
      lines.push('      (known viewer quirk: shader_loader.gd also tries to decode a PNG as JPEG after the PNG');
      lines.push('       loaded fine; the PNG texture is still applied)');
    }
  }
  if (verbose && r.raw) {
    for (const e of r.raw.entries) lines.push(`    | ${e.kind}: ${e.text}`);
  }
  if (r.screenshot) lines.push(`    screenshot: ${r.screenshot}`);
  else if (r.screenshotSkipped) lines.push(`    screenshot: ${r.screenshotSkipped}`);
  return lines.join('\n');
}

async function main(argv) {
  let o;
  try {
    o = parseArgs(argv);
  } catch (e) {
    process.stderr.write(`godot-check: ${e.message}\n\n${USAGE}`);
    return 2;
  }
  if (o.help) { process.stdout.write(USAGE); return 0; }
  let jobs;
  try {
    const used = new Set();
    jobs = o.files.map((file, i) => ({
      file, params: [], display: null,
      screenshot: o.screenshot ? screenshotPath(o.screenshot, file, i, o.files.length, used) : null,
    }));
    if (o.jobs) jobs = jobs.concat(readJobs(o.jobs));
  } catch (e) {
    process.stderr.write(`godot-check: ${e.message}\n`);
    return 2;
  }
  if (!jobs.length) {
    if (o.jobs) return 0; // an empty jobs list: nothing to check
    process.stderr.write(USAGE);
    return 2;
  }

  const checker = new GodotChecker({ verbose: o.verbose && !o.json });
  let failed = 0;
  const stamp = (s) => { if (o.timing) process.stderr.write(`# ${s}\n`); };
  try {
    try {
      const t = await checker.boot();
      stamp(`boot ${fmtMs(t.bootMs)} (server ${t.serverMs} ms, chromium ${fmtMs(t.browserMs)}, ` +
        `page + Godot ready ${fmtMs(t.godotMs)}; renderer: ${checker.bootInfo.gl})`);
      // In --json mode the first line describes the boot (it has no "file").
      if (o.json) process.stdout.write(JSON.stringify({ boot: { ...t, renderer: checker.bootInfo.gl } }) + '\n');
    } catch (e) {
      process.stderr.write(`godot-check: could not boot Godot: ${e.message}\n`);
      return 2;
    }
    const times = [];
    for (let i = 0; i < jobs.length; i++) {
      const job = jobs[i];
      const file = job.file;
      let code;
      try {
        code = fs.readFileSync(file, 'utf8');
      } catch (e) {
        failed++;
        const msg = `cannot read file: ${e.code || e.message}`;
        if (o.json) process.stdout.write(JSON.stringify({ file, ok: false, errors: [{ kind: 'harness', message: msg }] }) + '\n');
        else process.stdout.write(`ERROR ${file}: ${msg}\n`);
        continue;
      }
      const r = await checker.check(code, {
        params: o.params.concat(job.params), display: job.display || o.display, screenshot: job.screenshot,
        timeoutMs: o.timeout * 1000,
      });
      times.push(r.ms);
      if (!r.ok) failed++;
      if (o.json) {
        process.stdout.write(JSON.stringify({
          file, ok: r.ok, line: r.line, message: r.primary ? r.primary.message : null,
          errors: r.errors, warnings: r.warnings, setupMessages: r.setup, stderr: r.stderr,
          errorLine: r.errorLine, uniforms: r.callbacks && r.callbacks.onShaderLoaded,
          onSuccessCalled: r.callbacks ? r.callbacks.onSuccess > 0 : false,
          screenshot: r.screenshot || null, ms: r.ms,
          entries: o.verbose && r.raw ? r.raw.entries : undefined,
        }) + '\n');
      } else {
        process.stdout.write(textReport(file, r, o.verbose) + '\n');
      }
      stamp(`${file}: ${r.ms} ms` + (r.answeredMs != null ? ` (Godot answered in ${r.answeredMs} ms)` : '') +
        (r.relaunchMs ? ` (including ${r.relaunchMs} ms to restart Godot)` : ''));
    }
    if (times.length) {
      const avg = Math.round(times.reduce((a, b) => a + b, 0) / times.length);
      stamp(`${times.length} file(s): mean ${avg} ms, min ${Math.min(...times)} ms, max ${Math.max(...times)} ms`);
    }
  } finally {
    await checker.close();
  }
  return failed ? 1 : 0;
}

module.exports = { main, parseArgs, paramValue, readJobs, screenshotPath, textReport, USAGE };
