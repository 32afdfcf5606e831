// Wiping's parts of the replay page: the trial's labels, the force set point on the F/T chart, and the
// table from above. A wiping result has no learning curve.
import { el } from '../svg.js';
import { channel } from '../recording.js';

export const task = 'wiping';
export const summaryKind = 'wiping_summary';

export function pickerLabel(trial) {
  return `${trial.id} · ${trial.attempts} stroke(s) · ${trial.success ? 'clean' : 'not clean'}`;
}

export function trialInfo(h) {
  const a = h.trial;
  return `${h.experiment} · group ${h.group} · seed ${h.seed} · ${a.attempts} stroke(s) · ${a.parts_in_zone} of ${a.parts} parts ` +
    `in the end zone · tree ${a.tree_status} · ${a.success ? 'clean' : 'not clean'}`;
}

/// Where the moving bodies start and where the parts end.
export function focusPoints(rec, at) {
  return [...rec.header.bodies.filter((b) => b.name !== 'table').map(at), ...(rec.header.trial.parts_final_m ?? [])];
}

/// The pad's force set point F_d and the contact threshold that ends an approach.
export function forceSeries(rec) {
  const th = rec.header.thresholds;
  return [
    { series: { label: 'F_d (set point)', stroke: '#ff7f0e', dash: [6, 4], width: 1 }, value: th.contact_force_n },
    { series: { label: 'contact threshold', stroke: '#222', dash: [6, 4], width: 1 }, value: th.contact_threshold_n },
  ];
}

/// The table from above, in millimetres: the parts where they started and where they ended, the pad's path
/// so far and the pad now (its footprint turned by its yaw).
export class TopView {
  constructor(container, rec) {
    this.rec = rec;
    const table = rec.header.bodies.find((b) => b.name === 'table');
    const [cx, cy] = table.pose, [w, d] = table.size_m;
    const mm = (p) => [(p[0] - cx) * 1e3, -(p[1] - cy) * 1e3];
    this.mm = mm;
    const W = w * 1e3, D = d * 1e3;
    const svg = el('svg', { viewBox: `${-W / 2 - 10} ${-D / 2 - 10} ${W + 20} ${D + 20}`, class: 'topview' }, container);
    el('rect', { x: -W / 2, y: -D / 2, width: W, height: D, class: 'table' }, svg);
    const part = rec.header.bodies.find((b) => b.name.startsWith('part'));
    const size = (part?.size_m[0] ?? 0.02) * 1e3;
    const square = (p, cls) => el('rect', { x: mm(p)[0] - size / 2, y: mm(p)[1] - size / 2, width: size, height: size, class: cls }, svg);
    for (const p of rec.header.trial.parts_initial_m ?? []) square(p, 'part-start');
    for (const p of rec.header.trial.parts_final_m ?? []) square(p, 'part-end');
    this.path = el('polyline', { points: '', class: 'pad-path' }, svg);
    this.points = [];
    for (let k = 0; k < rec.header.frame_count; k += 5) this.points.push(mm(channel(rec, k, 'pose:tool', 3)).map((v) => v.toFixed(1)).join(','));
    const pad = rec.header.bodies.find((b) => b.name === 'tool');
    const [pw, pd] = pad.size_m.map((v) => v * 1e3);
    this.pad = el('rect', { x: -pw / 2, y: -pd / 2, width: pw, height: pd, class: 'pad' }, svg);
    this.legend = 'mm on the table; hollow: parts at the start; filled: at the end; line: the pad\'s path so far; orange: the pad';
  }

  show(k) {
    const p = channel(this.rec, k, 'pose:tool', 7);
    const [x, y] = this.mm(p);
    const yaw = Math.atan2(2 * (p[6] * p[5] + p[3] * p[4]), 1 - 2 * (p[4] * p[4] + p[5] * p[5]));
    this.pad.setAttribute('transform', `translate(${x.toFixed(2)} ${y.toFixed(2)}) rotate(${(-yaw * 180 / Math.PI).toFixed(2)})`);
    this.path.setAttribute('points', this.points.slice(0, Math.floor(k / 5) + 1).join(' '));
  }
}
