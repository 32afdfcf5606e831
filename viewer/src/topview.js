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

  show(k, t) {
    const tool = channel(this.rec, k, 'pose:tool', 3);
    this.peg.setAttribute('cx', ((tool[0] - this.centre[0]) * 1e3).toFixed(3));
    this.peg.setAttribute('cy', (-(tool[1] - this.centre[1]) * 1e3).toFixed(3));
    let current = this.attempts.findIndex((a) => t <= a.end);
    this.attempts.forEach((a, i) => a.dot.classList.toggle('current', i === current));
  }
}
