// Decodes a trial recording (.rec, layout in lib/tasks/include/tasks/recording/trial_recording.hpp).
import { unzlibSync } from 'fflate';
import { addLinkPoseChannels } from './kinematics.js';

export function base64ToBytes(b64) {
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return bytes;
}

function unshuffle(raw, at, rows, columns) {
  const out = new Float32Array(rows * columns);
  const bytes = new Uint8Array(out.buffer);  // little-endian, as every machine the page runs on
  for (let b = 0; b < 4; ++b)
    for (let c = 0; c < columns; ++c)
      for (let r = 0; r < rows; ++r) bytes[4 * (r * columns + c) + b] = raw[at++];
  return out;
}

export function decodeRecording(bytes) {
  const magic = new TextDecoder().decode(bytes.subarray(0, 8));
  if (magic !== 'SKREC01\n') throw new Error('not a trial recording');
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const h = view.getUint32(8, true);
  const header = JSON.parse(new TextDecoder().decode(bytes.subarray(12, 12 + h)));
  const offsets = {};
  let stride = 0;
  for (const c of header.channels) {
    offsets[c.name] = stride;
    stride += c.size;
  }
  // The payload is deflated, each array stored column by column and byte plane by byte plane.
  const raw = unzlibSync(bytes.subarray(12 + h));
  const frames = unshuffle(raw, 0, header.frame_count, stride);
  const contacts = unshuffle(raw, 4 * frames.length, header.contact_count, 6);
  const contactStart = new Uint32Array(header.frame_count + 1);
  for (let k = 0; k < header.frame_count; ++k)
    contactStart[k + 1] = contactStart[k] + frames[k * stride + offsets.contacts];
  const times = new Float32Array(header.frame_count);
  for (let k = 0; k < header.frame_count; ++k) times[k] = frames[k * stride];
  // An arm's links: from the joint positions and the header's chain (older files stored their poses).
  return addLinkPoseChannels({ header, stride, offsets, frames, contacts, contactStart, times });
}

/// The frame shown at time t: the last one at or before t.
export function frameAt(rec, t) {
  const times = rec.times;
  let lo = 0, hi = times.length - 1;
  if (hi < 0 || t <= times[0]) return 0;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid] <= t + 1e-7) lo = mid; else hi = mid - 1;
  }
  return lo;
}

export function channel(rec, k, name, size) {
  const at = k * rec.stride + rec.offsets[name];
  return rec.frames.subarray(at, at + size);
}

export const STATUS = ['IDLE', 'RUNNING', 'SUCCESS', 'FAILURE'];

/// Status of every node at time t from the tick trace (transitions [t_s, uid, to] in event order).
export function statusesAt(tree, t) {
  const status = new Array(tree.nodes.length).fill(0);
  for (const [ts, uid, to] of tree.transitions) {
    if (ts > t + 1e-7) break;
    status[uid] = to;
  }
  return status;
}
