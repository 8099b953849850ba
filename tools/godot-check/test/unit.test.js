'use strict';
// Fast tests of the parts that need no browser.
const test = require('node:test');
const assert = require('node:assert');
const { analyze, groupStderr } = require('../lib/driver');
const { parseArgs, paramValue, screenshotPath } = require('../lib/cli');

const E = (kind, text) => ({ t: 0, kind, text });

test('a shader compile error is found although the viewer calls onSuccess', () => {
  // Exactly what Godot 4.6 (web export) logged for `float x = vec3(1.0);`.
  const r = analyze({ entries: [
    E('harness', '--- loadShader ---'),
    E('print', '[ShaderLoader] load_shader() called, len=82'),
    E('print', '--Main Shader--'),
    E('print', '    2 | void fragment(){'),
    E('print', 'E   3->  float x = vec3(1.0);'),
    E('printerr', "SHADER ERROR: Invalid assignment of 'vec3' to 'float'."),
    E('printerr', '   at: (null) (:3)'),
    E('printerr', 'ERROR: Shader compilation failed.'),
    E('printerr', '   at: set_code (drivers/gles3/storage/material_storage.cpp:3069)'),
    E('print', '[ShaderLoader] load_shader: shader applied'),
    E('onSuccess', ''),
    E('onShaderLoaded', '{"shaderType":"spatial","uniforms":[]}'),
  ] });
  assert.strictEqual(r.ok, false);
  assert.strictEqual(r.line, 3);
  assert.strictEqual(r.primary.message, "Invalid assignment of 'vec3' to 'float'.");
  assert.strictEqual(r.errorLine, 'E   3->  float x = vec3(1.0);');
  assert.strictEqual(r.callbacks.onSuccess, 1);
  assert.deepStrictEqual(r.callbacks.onShaderLoaded, { shaderType: 'spatial', uniforms: [] });
});

test('a clean load is OK', () => {
  const r = analyze({ entries: [
    E('print', '[ShaderLoader] load_shader: shader applied'), E('onSuccess', ''),
  ] });
  assert.strictEqual(r.ok, true);
  assert.strictEqual(r.errors.length, 0);
});

test('multi-line GLSL link errors are grouped and repeats collapsed', () => {
  const block = [
    'ERROR: SceneShaderGLES3: Program linking failed:',
    'Size of uniform block MaterialUniforms in VERTEX shader exceeds GL_MAX_UNIFORM_BLOCK_SIZE (65536)',
    '',
    '   at: _display_error_with_code (drivers/gles3/shader_gles3.cpp:259)',
  ];
  const entries = [E('onSuccess', '')];
  for (let i = 0; i < 3; i++) for (const l of block) entries.push(E('printerr', l));
  entries.push(E('printerr', 'WARNING: shader failed to compile, unable to bind shader.'));
  entries.push(E('printerr', '   at: _version_bind_shader (./drivers/gles3/shader_gles3.h:217)'));
  const r = analyze({ entries });
  assert.strictEqual(r.ok, false);
  assert.strictEqual(r.errors.length, 1);
  assert.strictEqual(r.errors[0].count, 3);
  assert.match(r.primary.detail.join(' '), /GL_MAX_UNIFORM_BLOCK_SIZE/);
  assert.strictEqual(r.warnings.length, 1);
});

test('messages printed while setting parameters do not fail the file', () => {
  const r = analyze({ entries: [
    E('onSuccess', ''),
    E('harness', 'setup-begin'),
    E('printerr', 'ERROR: Condition "err" is true. Returning: Ref<Image>()'),
    E('printerr', '   at: _jpeg_turbo_mem_loader_func (modules/jpg/image_loader_libjpeg_turbo.cpp:104)'),
    E('harness', 'setup-end'),
  ] });
  assert.strictEqual(r.ok, true);
  assert.strictEqual(r.setup.length, 1);
});

test('viewer giving up and timeouts are errors', () => {
  assert.strictEqual(analyze({ entries: [], gaveUp: '[ShaderLoader] _load_shader_from_js: empty code' }).ok, false);
  assert.strictEqual(analyze({ entries: [], timedOut: true }).ok, false);
  assert.strictEqual(analyze({ entries: [E('onSuccess', '')] }, ['some console.error']).ok, false);
});

test('groupStderr reads the line of a SHADER ERROR', () => {
  const g = groupStderr(['SHADER ERROR: Expected a \';\'.', '   at: (null) (:4)']);
  assert.strictEqual(g[0].line, 4);
  assert.strictEqual(g[0].kind, 'SHADER ERROR');
});

test('command line parsing', () => {
  const o = parseArgs(['--screenshot', 'o.png', '--param', 'a=1,0,0', '--param=b=0.5', '--display', 'Plane', 'x.gdshader']);
  assert.strictEqual(o.screenshot, 'o.png');
  assert.deepStrictEqual(o.params, [['a', '[1,0,0]'], ['b', '0.5']]);
  assert.strictEqual(o.display, 'Plane');
  assert.deepStrictEqual(o.files, ['x.gdshader']);
  assert.throws(() => parseArgs(['--param', 'novalue']));
  assert.throws(() => parseArgs(['--display', 'Cube']));
  assert.throws(() => parseArgs(['--bogus']));
});

test('parameter values are passed in the forms the viewer parses', () => {
  assert.strictEqual(paramValue('true'), 'true');
  assert.strictEqual(paramValue('0.25'), '0.25');
  assert.strictEqual(paramValue('1, 0.5, 0'), '[1,0.5,0]');
  assert.strictEqual(paramValue('[1,0,0,1]'), '[1,0,0,1]');
  assert.match(paramValue('@' + __dirname + '/fixtures/checker.png'), /^data:image\/png;base64,iVBOR/);
});

test('screenshot names for several files', () => {
  const used = new Set();
  assert.strictEqual(screenshotPath('out.png', 'a/x.gdshader', 0, 1, used), 'out.png');
  assert.strictEqual(screenshotPath('s/out.png', 'a/x.gdshader', 0, 2, used), 's/out-x.png');
  assert.strictEqual(screenshotPath('s/out.png', 'b/x.gdshader', 1, 2, used), 's/out-2-x.png');
});

test('a jobs file gives each file its own parameters and screenshot (toonc)', () => {
  const { readJobs } = require('../lib/cli');
  const jobs = readJobs('/tmp/x/jobs.json', JSON.stringify([
    { file: 'a/toon.gdshader', params: { base_color: [0.5, 0.25, 1], band_threshold: 0.3, flag: true }, screenshot: 'a.png' },
    { file: '/abs/outline.gdshader', params: [['tex', '@' + __dirname + '/fixtures/checker.png']], display: 'Plane' },
    { file: 'c.gdshader', params: { c: '1,0,0', g: { type: 'gradient1d', stops: [[0, 0, 0, 0, 1]] } } },
  ]));
  assert.strictEqual(jobs[0].file, '/tmp/x/a/toon.gdshader');
  assert.deepStrictEqual(jobs[0].params, [['base_color', '[0.5,0.25,1]'], ['band_threshold', '0.3'], ['flag', 'true']]);
  assert.strictEqual(jobs[0].screenshot, '/tmp/x/a.png');
  assert.strictEqual(jobs[1].file, '/abs/outline.gdshader');
  assert.strictEqual(jobs[1].display, 'Plane');
  assert.match(jobs[1].params[0][1], /^data:image\/png;base64,/);
  assert.deepStrictEqual(jobs[2].params[0], ['c', '[1,0,0]']);
  assert.deepStrictEqual(JSON.parse(jobs[2].params[1][1]), { type: 'gradient1d', stops: [[0, 0, 0, 0, 1]] });
  assert.throws(() => readJobs('j.json', '{}'), /JSON array/);
  assert.throws(() => readJobs('j.json', '[{}]'), /needs "file"/);
  assert.throws(() => readJobs('j.json', '[{"file":"x","display":"Cube"}]'), /display/);
  assert.throws(() => parseArgs(['--jobs']));
  assert.strictEqual(parseArgs(['--jobs', 'j.json']).jobs, 'j.json');
});

test('wgsl-check pairs every fragment entry with the vertex entry and lists its attribute locations', () => {
  const { pipelinesOf } = require('../lib/wgsl_check');
  const code = '@vertex\nfn edges_vs(@builtin(vertex_index) i: u32) -> @builtin(position) vec4f { return vec4f(0.0); }\n' +
    '@fragment\nfn edges_fs() -> @location(0) vec4f { return vec4f(0.0); }\n' +
    '@fragment\nfn edges_dilate_fs() -> @location(0) vec4f { return vec4f(0.0); }\n';
  assert.deepStrictEqual(pipelinesOf(code), [
    { vertex: 'edges_vs', fragment: 'edges_fs', vertexInputs: [] },
    { vertex: 'edges_vs', fragment: 'edges_dilate_fs', vertexInputs: [] },
  ]);
  const toon = '@vertex\nfn toon_vs(@location(0) position: vec3f, @location(1) normal: vec3<f32>, @location(2) texcoord: vec2f,\n' +
    '  @location(4) color: vec4f, @location(6) weight: f32) -> V {}\n@fragment\nfn toon_fs(in: V) -> @location(0) vec4f {}';
  assert.deepStrictEqual(pipelinesOf(toon), [{
    vertex: 'toon_vs', fragment: 'toon_fs',
    vertexInputs: [{ location: 0, components: 3 }, { location: 1, components: 3 }, { location: 2, components: 2 },
      { location: 4, components: 4 }, { location: 6, components: 1 }],
  }]);
});

test('wgsl-check and wgsl-render share one command line: inputs, --json, --timeout-ms, --without-webgpu', () => {
  const { parseArgs, WEBGPU_ARGS } = require('../lib/webgpu_page');
  const o = parseArgs(['--json', '--timeout-ms', '5000', 'a.json', 'b.json']);
  assert.deepStrictEqual(o.inputs, ['a.json', 'b.json']);
  assert.strictEqual(o.json, true);
  assert.strictEqual(o.timeoutMs, 5000);
  assert.deepStrictEqual(o.chromiumArgs, WEBGPU_ARGS);
  const off = parseArgs(['--without-webgpu', 'a.json']).chromiumArgs;
  assert.ok(off.includes('--disable-webgpu') && !off.some((a) => a.startsWith('--enable-unsafe-webgpu')));
  assert.strictEqual(parseArgs(['--bogus', 'a.json']), null);
  assert.strictEqual(parseArgs(['--json']), null);  // no input
});
