// npm run bench:wasm — search µs/query in wasm beside native, on the same database
// (default data, same seed and minutes) and the same deterministic queries (wasm/search_timing.h).
// Also times Database.synthesize in wasm. Native figures come from `mmrl fixture --bench-out`.
import fs from 'node:fs';
import { performance } from 'node:perf_hooks';
import { loadMmrl, nativeFixture } from './mmrl_module.mjs';

const minutes = Number(process.env.MMRL_BENCH_MINUTES ?? 10);
const queries = Number(process.env.MMRL_BENCH_QUERIES ?? 300);
const seed = 7, mirror = true;

let native = null;
try {
  const file = nativeFixture(`bench_search_${minutes}min.json`, (out) => [
    'fixture', '--out', out.replace(/\.json$/, '_core.json'), '--bench-out', out,
    '--bench-minutes', String(minutes), '--bench-queries', String(queries), '--seed', String(seed)]);
  native = JSON.parse(fs.readFileSync(file, 'utf8'));
} catch (e) {
  console.log(`bench: no native figures (${e.message})`);
}

const M = await loadMmrl();
let t0 = performance.now();
const db = M.Database.synthesize(seed, minutes, mirror);
const synthMs = performance.now() - t0;
t0 = performance.now();
const index = new M.SearchIndex(db);
const indexMs = performance.now() - t0;
index.searchTiming(20);  // warm-up (JIT tiers)
const w = index.searchTimingSeeded(queries, 1);

console.log(`database: ${minutes} min default data (seed ${seed}, mirror), ${db.frames()} frames, id ${db.id()}`);
console.log(`wasm Database.synthesize: ${(synthMs / 1000).toFixed(2)} s; SearchIndex build: ${indexMs.toFixed(0)} ms`);
const row = (name, brute, idx) => console.log(`${name.padEnd(8)} brute ${brute.toFixed(1).padStart(8)} us/query   index ${idx.toFixed(1).padStart(8)} us/query`);
row('wasm', w.usBrute, w.usIndex);
if (native) {
  if (native.db_id !== db.id()) console.log(`bench: warning: native database id ${native.db_id} differs from wasm's ${db.id()}`);
  row('native', native.us_brute, native.us_index);
  console.log(`wasm/native: brute x${(w.usBrute / native.us_brute).toFixed(2)}, index x${(w.usIndex / native.us_index).toFixed(2)}`);
}
if (w.mismatches) console.log(`bench: ${w.mismatches} index results differ from brute force`);
index.delete(); db.delete();
