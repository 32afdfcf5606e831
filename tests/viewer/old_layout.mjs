// Rewrites a result's arm recordings in the layout older harnesses wrote (every link's pose per frame, no
// chain in the header), so that the browser test checks that the page still draws such files.
// Usage: node old_layout.mjs RESULT_DIR OUT_DIR   (OUT_DIR gets a copy of the result, recordings rewritten)
import { cpSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { deflateSync, inflateSync } from 'node:zlib';
import { chainPoses } from './poses.mjs';

const [from, to] = process.argv.slice(2);
cpSync(from, to, { recursive: true });

const shuffle = (frames, rows, columns) => {
  const bytes = new Uint8Array(frames.buffer), out = Buffer.alloc(bytes.length);
  let at = 0;
  for (let b = 0; b < 4; ++b)
    for (let c = 0; c < columns; ++c)
      for (let r = 0; r < rows; ++r) out[at++] = bytes[4 * (r * columns + c) + b];
  return out;
};
const unshuffle = (raw, at, rows, columns) => {
  const out = new Float32Array(rows * columns), bytes = new Uint8Array(out.buffer);
  for (let b = 0; b < 4; ++b)
    for (let c = 0; c < columns; ++c)
      for (let r = 0; r < rows; ++r) bytes[4 * (r * columns + c) + b] = raw[at++];
  return out;
};

let rewritten = 0;
for (const file of readdirSync(join(to, 'runs')).filter((f) => f.endsWith('.rec'))) {
  const b = readFileSync(join(to, 'runs', file));
  const h = b.readUInt32LE(8);
  const header = JSON.parse(b.toString('utf8', 12, 12 + h));
  const chain = header.chain;
  if (!chain) continue;
  const n = header.frame_count;
  const stride = header.channels.reduce((s, c) => s + c.size, 0);
  const raw = inflateSync(b.subarray(12 + h));
  const frames = unshuffle(raw, 0, n, stride), contacts = raw.subarray(4 * frames.length);
  // The joint channel becomes one pose channel per link, where it was.
  const channels = header.channels.flatMap((c) => (c.name === chain.channel ? chain.joints.map((j) => ({ name: 'pose:' + j.child, size: 7 })) : [c]));
  const oldStride = channels.reduce((s, c) => s + c.size, 0);
  const old = new Float32Array(n * oldStride);
  for (let k = 0; k < n; ++k) {
    const row = [];
    let at = k * stride;
    for (const c of header.channels) {
      const values = frames.subarray(at, at + c.size);
      if (c.name === chain.channel) {
        const poses = chainPoses(chain, Array.from(values));
        for (const j of chain.joints) row.push(...poses[j.child]);
      } else {
        row.push(...values);
      }
      at += c.size;
    }
    old.set(row, k * oldStride);
  }
  delete header.chain;
  header.channels = channels;
  let json = JSON.stringify(header);
  json += ' '.repeat((4 - ((12 + Buffer.byteLength(json)) % 4)) % 4);
  const size = Buffer.alloc(4);
  size.writeUInt32LE(Buffer.byteLength(json));
  const payload = deflateSync(Buffer.concat([shuffle(old, n, oldStride), contacts]));
  writeFileSync(join(to, 'runs', file), Buffer.concat([b.subarray(0, 8), size, Buffer.from(json), payload]));
  ++rewritten;
}
console.log(`     ${rewritten} arm recording(s) rewritten with per-link poses (the older layout)`);
if (rewritten === 0) process.exit(1);
