// Peg-ring from above, in millimetres around the ring's true centre: the hole, the calibration probes, the
// trial's attempt points (numbered), the policy's predicted corrections, and the peg where it is now.
import { el } from './svg.js';
import { channel } from './recording.js';

export class TopView {
  constructor(container) {
    this.container = container;
  }

  load(rec) {
    this.container.textContent = '';
    this.rec = rec;
    this.wiping = rec.header.task === 'wiping';
    if (this.wiping) return this.loadWiping(rec);
    const trial = rec.header.trial;
    const ring = rec.header.bodies.find((b) => b.shape === 'ring');
    this.centre = trial.ring_center_m;
    const mm = (p) => [(p[0] - this.centre[0]) * 1e3, -(p[1] - this.centre[1]) * 1e3];  // y up on screen
    const R = 9;
    const svg = el('svg', { viewBox: `${-R} ${-R} ${2 * R} ${2 * R}`, class: 'topview' }, this.container);
    el('circle', { cx: 0, cy: 0, r: 0.5 * ((ring?.inner_diameter_m ?? 0.04) - (rec.header.bodies.find((b) => b.name === 'tool')?.diameter_m ?? 0.038)) * 1e3, class: 'clearance' }, svg);
    for (let r = 1; r <= 5; ++r) el('circle', { cx: 0, cy: 0, r, class: 'grid' }, svg);
    el('line', { x1: -0.6, y1: 0, x2: 0.6, y2: 0, class: 'centre' }, svg);
    el('line', { x1: 0, y1: -0.6, x2: 0, y2: 0.6, class: 'centre' }, svg);
    for (const probe of rec.header.run_header.calibration ?? []) {
      const p = [probe.point_m[0] * 1e3, -probe.point_m[1] * 1e3];
      el('circle', { cx: p[0], cy: p[1], r: 0.18, class: 'probe' }, svg);
    }
    this.attempts = [];
    trial.attempt_log.forEach((a, i) => {
      const p = mm(a.point_m);
      if (a.has_prediction) {
        const q = mm([a.point_m[0] + a.prediction_m[0], a.point_m[1] + a.prediction_m[1]]);
        el('line', { x1: p[0], y1: p[1], x2: q[0], y2: q[1], class: 'prediction' }, svg);
        el('circle', { cx: q[0], cy: q[1], r: 0.12, class: 'predicted' }, svg);
      }
      const dot = el('circle', { cx: p[0], cy: p[1], r: 0.28, class: a.detected_success ? 'attempt success' : 'attempt' }, svg);
      const label = el('text', { x: p[0] + 0.35, y: p[1] - 0.3, class: 'attempt-label' }, svg);
      label.textContent = String(i + 1);
      this.attempts.push({ dot, end: a.end_time_s });
    });
    this.peg = el('circle', { cx: 0, cy: 0, r: 0.35, class: 'peg' }, svg);
    const legend = document.createElement('div');
    legend.className = 'topview-legend';
    legend.textContent = 'mm around the true centre (+); grey: calibration probes; numbered: attempts; blue: predicted corrections; circle: clearance';
    this.container.appendChild(legend);
  }

  // Wiping from above, in millimetres on the table: where the parts started and ended, the pad's path so far
  // and the pad now (its footprint turned by its yaw).
  loadWiping(rec) {
    const table = rec.header.bodies.find((b) => b.name === 'table');
    const [cx, cy] = table.pose, [w, d] = table.size_m;
    this.mm = (p) => [(p[0] - cx) * 1e3, -(p[1] - cy) * 1e3];
    const W = w * 1e3, D = d * 1e3;
    const svg = el('svg', { viewBox: `${-W / 2 - 10} ${-D / 2 - 10} ${W + 20} ${D + 20}`, class: 'topview' }, this.container);
    el('rect', { x: -W / 2, y: -D / 2, width: W, height: D, class: 'table' }, svg);
    const part = rec.header.bodies.find((b) => b.name.startsWith('part'));
    const size = (part?.size_m[0] ?? 0.02) * 1e3;
    const square = (p, cls) => el('rect', { x: this.mm(p)[0] - size / 2, y: this.mm(p)[1] - size / 2, width: size, height: size, class: cls }, svg);
    for (const p of rec.header.trial.parts_initial_m ?? []) square(p, 'part-start');
    for (const p of rec.header.trial.parts_final_m ?? []) square(p, 'part-end');
    this.path = el('polyline', { points: '', class: 'pad-path' }, svg);
    this.points = [];
    for (let k = 0; k < rec.header.frame_count; k += 5) this.points.push(this.mm(channel(rec, k, 'pose:tool', 3)).map((v) => v.toFixed(1)).join(','));
    const pad = rec.header.bodies.find((b) => b.name === 'tool');
    this.padSize = pad.size_m.map((v) => v * 1e3);
    this.pad = el('rect', { x: -this.padSize[0] / 2, y: -this.padSize[1] / 2, width: this.padSize[0], height: this.padSize[1], class: 'pad' }, svg);
    const legend = document.createElement('div');
    legend.className = 'topview-legend';
    legend.textContent = 'mm on the table; hollow: parts at the start; filled: at the end; line: the pad\'s path so far; orange: the pad';
    this.container.appendChild(legend);
  }

  showWiping(k) {
    const p = channel(this.rec, k, 'pose:tool', 7);
    const [x, y] = this.mm(p);
    const yaw = Math.atan2(2 * (p[6] * p[5] + p[3] * p[4]), 1 - 2 * (p[4] * p[4] + p[5] * p[5]));
    this.pad.setAttribute('transform', `translate(${x.toFixed(2)} ${y.toFixed(2)}) rotate(${(-yaw * 180 / Math.PI).toFixed(2)})`);
    this.path.setAttribute('points', this.points.slice(0, Math.floor(k / 5) + 1).join(' '));
  }

  show(k, t) {
    if (this.wiping) return this.showWiping(k);
    const tool = channel(this.rec, k, 'pose:tool', 3);
    this.peg.setAttribute('cx', ((tool[0] - this.centre[0]) * 1e3).toFixed(3));
    this.peg.setAttribute('cy', (-(tool[1] - this.centre[1]) * 1e3).toFixed(3));
    let current = this.attempts.findIndex((a) => t <= a.end);
    this.attempts.forEach((a, i) => a.dot.classList.toggle('current', i === current));
  }
}
