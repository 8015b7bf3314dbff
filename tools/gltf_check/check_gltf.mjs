#!/usr/bin/env node
// Checks glTF/GLB files written by the transcoder: Khronos' validator on every file and, with --load,
// a real load through gltf-transform with Draco decoding (a second, independent reader).
//   node tools/gltf_check/check_gltf.mjs [--allow-extension NAME]... [--load] [--json] FILE...
// Exit status: 0 every file passes, 1 some file fails, 2 usage error.
import fs from 'node:fs/promises';
import path from 'node:path';
import {validateBytes, version as validatorVersion} from 'gltf-validator';
import {NodeIO} from '@gltf-transform/core';
import {ALL_EXTENSIONS} from '@gltf-transform/extensions';
import draco3d from 'draco3dgltf';

const USAGE = 'usage: node check_gltf.mjs [--allow-extension NAME]... [--load] [--json] FILE.gltf|FILE.glb...';
const SEVERITY = ['error', 'warning', 'info', 'hint'];
// The codes validators emit for a well-formed but unknown extension name, both at /extensionsUsed/i.
// The pinned 2.0.0-dev.3.10 emits only UNSUPPORTED_EXTENSION, as an info; 2.0.0-dev.3.9 also warns
// UNRESERVED_EXTENSION_PREFIX, and 2.0.0-dev.3.2 made UNSUPPORTED_EXTENSION a warning. Tolerating both
// (only when they point at an allowed name) keeps a validator change from failing every IWAVELET file.
const UNKNOWN_EXTENSION_CODES = new Set(['UNRESERVED_EXTENSION_PREFIX', 'UNSUPPORTED_EXTENSION']);
const TEXT_PER_CODE = 3;
const MODES = ['POINTS', 'LINES', 'LINE_LOOP', 'LINE_STRIP', 'TRIANGLES', 'TRIANGLE_STRIP', 'TRIANGLE_FAN'];

function usage(message) {
  console.error(`check_gltf: ${message}\n${USAGE}`);
  process.exit(2);
}

function parseArgs(argv) {
  const opts = {allowed: new Set(), load: false, json: false, files: []};
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--allow-extension') {
      const name = argv[++i];
      if (!name || name.startsWith('--')) usage('--allow-extension needs an extension NAME');
      opts.allowed.add(name);
    } else if (a === '--load') opts.load = true;
    else if (a === '--json') opts.json = true;
    else if (a === '-h' || a === '--help') { console.log(USAGE); process.exit(0); }
    else if (a.startsWith('-')) usage(`unknown option ${a}`);
    else if (!/\.(gltf|glb)$/i.test(a)) usage(`not a .gltf or .glb file: ${a}`);
    else opts.files.push(a);
  }
  if (opts.files.length === 0) usage('no input file');
  return opts;
}

// Resolves a relative URI from the asset to a path inside the asset's folder, or throws: a transcoder
// output must be self-contained, and a checker must not read arbitrary files named by its input.
function resolveInside(dir, uri) {
  if (/^[a-z][a-z0-9+.-]*:/i.test(uri)) throw new Error(`not a relative URI: ${uri}`);
  const p = path.resolve(dir, decodeURIComponent(uri));
  const rel = path.relative(dir, p);
  if (rel === '' || rel.startsWith('..') || path.isAbsolute(rel)) throw new Error(`outside the asset's folder: ${uri}`);
  return p;
}

async function validate(file, bytes, allowed) {
  const dir = path.dirname(path.resolve(file));
  const report = await validateBytes(new Uint8Array(bytes), {
    uri: path.basename(file),
    maxIssues: 0, // unlimited: a truncated list could hide the one error that matters
    writeTimestamp: false,
    externalResourceFunction: async (uri) => new Uint8Array(await fs.readFile(resolveInside(dir, uri))),
  });
  // Which extension each /extensionsUsed/i pointer names, to match tolerated codes to allowed names.
  const used = report.info?.extensionsUsed ?? [];
  const issues = report.issues;
  const messages = issues.messages.map((m) => {
    const msg = {severity: SEVERITY[m.severity], code: m.code, pointer: m.pointer ?? '', message: m.message};
    const at = /^\/extensionsUsed\/(\d+)$/.exec(msg.pointer);
    if (m.severity === 1 && UNKNOWN_EXTENSION_CODES.has(m.code) && at && allowed.has(used[Number(at[1])]))
      msg.tolerated = used[Number(at[1])];
    return msg;
  });
  const failed = messages.some((m) => m.severity === 'error' || (m.severity === 'warning' && !m.tolerated));
  return {version: report.validatorVersion, errors: issues.numErrors, warnings: issues.numWarnings,
          infos: issues.numInfos, hints: issues.numHints, truncated: issues.truncated, messages, failed,
          extensionsRequired: report.info?.extensionsRequired ?? [],
          externalUris: (report.info?.resources ?? []).filter((r) => r.storage === 'external').map((r) => r.uri)};
}

let ioPromise;
function makeIO() {
  // One IO for all files; the Draco decoder is a WebAssembly module worth building only once.
  ioPromise ??= draco3d.createDecoderModule().then((decoder) =>
    new NodeIO().registerExtensions(ALL_EXTENSIONS).registerDependencies({'draco3d.decoder': decoder}));
  return ioPromise;
}

async function load(file, {extensionsRequired, externalUris}, allowed) {
  // NodeIO would read any path an asset names; refuse the same URIs the validator was refused.
  const dir = path.dirname(path.resolve(file));
  try {
    externalUris.forEach((uri) => resolveInside(dir, uri));
  } catch (e) {
    return {status: 'failed', error: `refused: ${e.message}`};
  }
  const io = await makeIO();
  const known = new Set(ALL_EXTENSIONS.map((e) => e.EXTENSION_NAME));
  // gltf-transform throws 'Missing required extension' for a required extension it does not know:
  // for an allowed one (the transcoder's --fallback none output) that is expected, not a failure.
  const unknownRequired = extensionsRequired.filter((n) => !known.has(n));
  if (unknownRequired.length > 0 && unknownRequired.every((n) => allowed.has(n)))
    return {status: 'skipped', reason: `requires ${unknownRequired.join(', ')}`};
  const warnings = [];
  // gltf-transform logs through console (info on stdout); collect instead, so --json stays parseable.
  const keep = (text) => warnings.push(String(text));
  io.setLogger({debug() {}, info() {}, warn: keep, error: keep});
  try {
    const doc = await io.read(file);
    const primitives = [];
    doc.getRoot().listMeshes().forEach((mesh, m) => mesh.listPrimitives().forEach((prim, p) => {
      primitives.push({mesh: m, primitive: p, mode: MODES[prim.getMode()] ?? prim.getMode(),
                       vertices: prim.getAttribute('POSITION')?.getCount() ?? 0,
                       indices: prim.getIndices()?.getCount() ?? null});
    }));
    return {status: 'ok', meshes: doc.getRoot().listMeshes().length, primitives, warnings};
  } catch (e) {
    return {status: 'failed', error: e.message, warnings};
  }
}

async function checkFile(file, opts) {
  const result = {file, pass: false};
  let bytes;
  try {
    bytes = await fs.readFile(file);
  } catch (e) {
    result.error = `cannot read: ${e.message}`;
    return result;
  }
  try {
    result.validator = await validate(file, bytes, opts.allowed);
  } catch (e) { // the validator rejects (rather than reports) on some inputs
    result.error = `validator threw: ${e?.message ?? e}`;
    return result;
  }
  result.load = opts.load ? await load(file, result.validator, opts.allowed) : null;
  result.pass = !result.validator.failed && result.load?.status !== 'failed';
  return result;
}

function printText(r) {
  const v = r.validator;
  if (!v) return console.log(`FAIL ${r.file}: ${r.error}`);
  console.log(`${r.pass ? 'PASS' : 'FAIL'} ${r.file}: ${v.errors} errors, ${v.warnings} warnings, ` +
              `${v.infos} infos, ${v.hints} hints`);
  // Real assets repeat one code thousands of times (fox.glb: 4183 ACCESSOR_JOINTS_USED_ZERO_WEIGHT), so
  // the text shows the first few of each code and a count; --json has every message.
  const shown = new Map();
  for (const m of v.messages.filter((m) => m.severity === 'error' || m.severity === 'warning')) {
    const key = `${m.severity} ${m.code}`;
    shown.set(key, (shown.get(key) ?? 0) + 1);
    if (shown.get(key) <= TEXT_PER_CODE)
      console.log(`  ${key} ${m.pointer || '/'}: ${m.message}` +
                  (m.tolerated ? ` (tolerated: --allow-extension ${m.tolerated})` : ''));
  }
  for (const [key, n] of shown) if (n > TEXT_PER_CODE) console.log(`  ${key}: ${n - TEXT_PER_CODE} more (--json lists all)`);
  const l = r.load;
  if (!l) return;
  if (l.status === 'skipped') console.log(`  load: skipped: ${l.reason}`);
  else if (l.status === 'failed') console.log(`  load: FAILED: ${l.error}`);
  else {
    console.log(`  load: ${l.meshes} meshes, ${l.primitives.length} primitives`);
    for (const p of l.primitives)
      console.log(`    mesh ${p.mesh} primitive ${p.primitive}: ${p.mode}, ${p.vertices} vertices, ` +
                  (p.indices === null ? 'not indexed' : `${p.indices} indices`));
  }
  for (const w of l.warnings ?? []) console.log(`  load warning: ${w}`);
}

const opts = parseArgs(process.argv.slice(2));
let allPass = true;
for (const file of opts.files) {
  const r = await checkFile(file, opts);
  if (r.validator) delete r.validator.failed; // internal; r.pass says it
  allPass &&= r.pass;
  opts.json ? console.log(JSON.stringify(r)) : printText(r);
}
if (!opts.json) console.error(`check_gltf (validator ${validatorVersion()}): ` +
                              `${allPass ? 'all files pass' : 'some files FAIL'}`);
process.exitCode = allPass ? 0 : 1; // not process.exit(): that may cut a piped stdout short
