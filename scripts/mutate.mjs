#!/usr/bin/env node
// Mutation testing: applies each one-line fault of tests/mutations.txt in turn, rebuilds the suites it
// names, runs them (ctest -L, stopping at the first failure) and restores the file. A fault is caught
// when a suite fails. Prints one line per fault and the kill ratio; writes build/mutation-report.txt.
//   node scripts/mutate.mjs [--build build/native] [--list tests/mutations.txt] [--only ID,ID] [--jobs N]
import fs from 'node:fs';
import path from 'node:path';
import { spawnSync } from 'node:child_process';

const root = path.resolve(path.dirname(new URL(import.meta.url).pathname), '..');
const args = process.argv.slice(2);
const opt = (name, fallback) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : fallback; };
const buildDir = path.resolve(root, opt('--build', 'build/native'));
const listFile = path.resolve(root, opt('--list', 'tests/mutations.txt'));
const only = opt('--only', '') ? new Set(opt('--only', '').split(',')) : null;
const jobs = opt('--jobs', process.env.MMRL_JOBS || '2');

function parse(text) {
  const out = [];
  for (const block of text.split(/\n\s*\n/)) {
    const lines = block.split('\n').filter((l) => l.trim() && !l.startsWith('#'));
    if (!lines.length) continue;
    const head = lines[0].match(/^\[([\w-]+)\]\s+(.+)$/);
    if (!head || lines.length !== 4 || !lines[2].startsWith('- ') || !lines[3].startsWith('+ '))
      throw new Error(`${listFile}: malformed block:\n${block}`);
    out.push({ id: head[1], labels: head[2].trim().split(/\s+/), file: lines[1].trim(), from: lines[2].slice(2), to: lines[3].slice(2) });
  }
  return out;
}

const run = (cmd, argv) => spawnSync(cmd, argv, { cwd: root, encoding: 'utf8', maxBuffer: 1 << 28 });
const targetsOf = (labels) => [...new Set(labels.flatMap((l) => (l === 'cli' ? ['mmrl', 'mmrl_cli_tests'] : [`mmrl_${l}_tests`])))];

const mutations = parse(fs.readFileSync(listFile, 'utf8')).filter((m) => !only || only.has(m.id));
let restoreFile = null, restoreText = null;
const restore = () => { if (restoreFile) fs.writeFileSync(restoreFile, restoreText); restoreFile = null; };
process.on('SIGINT', () => { restore(); process.exit(130); });

const results = [];
for (const m of mutations) {
  const file = path.join(root, m.file);
  const original = fs.readFileSync(file, 'utf8');
  const count = original.split(m.from).length - 1;
  const t0 = Date.now();
  let result;
  if (count !== 1) {
    result = `stale (the original occurs ${count} times)`;
  } else {
    restoreFile = file; restoreText = original;
    fs.writeFileSync(file, original.replace(m.from, m.to));
    try {
      const build = run('cmake', ['--build', buildDir, '-j', jobs, '--target', ...targetsOf(m.labels)]);
      if (build.status !== 0) {
        result = 'does not compile';
      } else {
        const ctest = run('ctest', ['--test-dir', buildDir, '-L', `^(${m.labels.join('|')})$`, '--stop-on-failure', '-j', jobs]);
        const failed = (ctest.stdout.match(/The following tests FAILED:[\s\S]*?\n\s+\d+ - ([^\n(]+)/) || [])[1];
        result = ctest.status !== 0 ? `caught by "${(failed || 'a failing suite').trim()}"` : 'MISSED';
      }
    } finally {
      restore();
    }
  }
  const line = `${m.id.padEnd(32)} ${result}  (${((Date.now() - t0) / 1000).toFixed(0)} s)`;
  console.log(line);
  results.push({ ...m, result, line });
}

// Rebuild with the original sources, so the build tree is as it was.
const all = [...new Set(mutations.flatMap((m) => targetsOf(m.labels)))];
if (all.length) run('cmake', ['--build', buildDir, '-j', jobs, '--target', ...all]);

const valid = results.filter((r) => r.result.startsWith('caught') || r.result === 'MISSED');
const caught = valid.filter((r) => r.result.startsWith('caught')).length;
const summary = `mutations: ${caught} of ${valid.length} caught (${valid.length ? ((100 * caught) / valid.length).toFixed(1) : 0}%)` +
  (results.length > valid.length ? `, ${results.length - valid.length} not applied (stale or not compiling)` : '');
console.log(summary);
fs.writeFileSync(path.join(root, 'build/mutation-report.txt'), results.map((r) => r.line).join('\n') + `\n${summary}\n`);
process.exit(valid.length && caught === valid.length ? 0 : 1);
