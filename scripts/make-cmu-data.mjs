#!/usr/bin/env node
// Curates the shipped CMU locomotion set, data/cmu/, from the real mocap beside the project
// (../shared/mocap, or MMRL_MOCAP_DIR): cmu16 copied as it is (30 fps, 19 joints), cmu-mb reduced to
// 60 fps without finger joints by `mmrl bvh reduce` (every other value kept as written, so the importer
// still meets the T-pose frames, all-zero rows and frozen starts). Writes data/cmu/manifest.csv.
// Usage: node scripts/make-cmu-data.mjs   (needs build/native/mmrl)
import fs from 'node:fs';
import path from 'node:path';
import crypto from 'node:crypto';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const mocap = path.resolve(process.env.MMRL_MOCAP_DIR || path.join(root, '..', 'shared', 'mocap'));
const out = path.join(root, 'data', 'cmu');
const mmrl = path.join(root, 'build', 'native', 'mmrl');
const FINGERS = ['LeftFingerBase', 'LThumb', 'RightFingerBase', 'RThumb'];

// RFC 4180-ish: commas inside double quotes stay.
function csvRows(text) {
  return text.trim().split(/\r?\n/).map((line) => {
    const cols = []; let cur = ''; let quoted = false;
    for (const ch of line) {
      if (ch === '"') quoted = !quoted;
      else if (ch === ',' && !quoted) { cols.push(cur); cur = ''; } else cur += ch;
    }
    cols.push(cur);
    return cols;
  });
}
const csvField = (v) => (/[",]/.test(String(v)) ? `"${String(v).replace(/"/g, '""')}"` : String(v));
const md5 = (file) => crypto.createHash('md5').update(fs.readFileSync(file)).digest('hex');
function header(file) {
  const text = fs.readFileSync(file, 'utf8');
  const frames = Number(/Frames:\s*(\d+)/.exec(text)[1]);
  const frameTime = Number(/Frame Time:\s*([0-9.eE+-]+)/.exec(text)[1]);
  return { frames, fps: Math.round(1 / frameTime * 1000) / 1000 };
}

if (!fs.existsSync(path.join(mocap, 'cmu16', 'manifest.csv'))) {
  console.error(`make-cmu-data: no real mocap at ${mocap} (set MMRL_MOCAP_DIR)`); process.exit(2);
}
if (!fs.existsSync(mmrl)) { console.error('make-cmu-data: build the CLI first (scripts/build-native.sh)'); process.exit(2); }

const rows = [['file', 'source', 'source_md5', 'frames', 'fps', 'duration_s', 'subject', 'holds',
  'approx_heading_change_deg', 'edit']];
for (const set of ['cmu16', 'cmu-mb']) {
  fs.mkdirSync(path.join(out, set), { recursive: true });
  const [head, ...takes] = csvRows(fs.readFileSync(path.join(mocap, set, 'manifest.csv'), 'utf8'));
  const col = (name) => head.indexOf(name);
  for (const t of takes) {
    const file = t[col('file')];
    const src = path.join(mocap, set, file);
    const dst = path.join(out, set, file);
    let edit;
    if (set === 'cmu16') {
      fs.copyFileSync(src, dst);
      edit = 'copied as it is';
    } else {
      execFileSync(mmrl, ['bvh', 'reduce', src, dst, '--every', '2', '--drop', ...FINGERS], { stdio: 'pipe' });
      edit = '120 -> 60 fps (every other frame); finger and thumb joints dropped (the hands end in End Sites)';
    }
    const { frames, fps } = header(dst);
    const notes = col('notes') >= 0 && t[col('notes')] ? `; ${t[col('notes')]} (source frame numbers)` : '';
    const tpose = set === 'cmu-mb' ? '; frame 0 is an added T-pose' : '';
    rows.push([`${set}/${file}`, `mocap/${set}/${file}`, md5(src), frames, fps, (frames / fps).toFixed(2),
      file.slice(0, 2), t[col('cmu_description')] + tpose + notes, t[col('approx_heading_change_deg')], edit]);
  }
}
fs.writeFileSync(path.join(out, 'manifest.csv'), rows.map((r) => r.map(csvField).join(',')).join('\n') + '\n');
fs.copyFileSync(path.join(mocap, 'LICENSE-CMU.txt'), path.join(out, 'LICENSE-CMU.txt'));
let bytes = 0;
for (const set of ['cmu16', 'cmu-mb']) for (const f of fs.readdirSync(path.join(out, set))) bytes += fs.statSync(path.join(out, set, f)).size;
console.log(`data/cmu: ${rows.length - 1} clips, ${(bytes / 1048576).toFixed(2)} MB of BVH`);
