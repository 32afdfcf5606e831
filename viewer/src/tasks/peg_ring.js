// Peg-ring's parts of the replay page: the trial's labels, the paper's two force decisions on the F/T chart,
// the top view around the ring's true centre, and the result's learning curve.
import { el } from '../svg.js';
import { channel } from '../recording.js';
import { learningCurve } from '../learning_curve.js';

export const task = 'peg_ring';
export const summaryKind = 'result';

export function pickerLabel(trial) {
  return `${trial.id} · ${trial.policy} · ${trial.attempts} attempt(s) · ${trial.success ? 'success' : 'failed'}`;
}

export function trialInfo(h) {
  const a = h.trial;
  return `${h.experiment} · group ${h.group} · seed ${h.seed} · insertion ${h.insertion} · policy ${h.policy} · ` +
    `${a.attempts} attempt(s), ${a.success ? 'force says inserted' : 'not inserted within the budget'}` +
    `${a.inserted ? ' (truth: inserted)' : ' (truth: not inserted)'}`;
}

/// The ring, where the camera looks (the arm's links and the peg are framed by the page).
export function focusPoints(rec, at) {
  return rec.header.bodies.filter((b) => b.shape === 'ring').map(at);
}

/// The paper's two decisions: |f| against h1 (contact), the distance to f_d against h2 (success).
export function forceSeries(rec, n, measured) {
  const th = rec.header.thresholds;
  const fd = rec.header.run_header.success_wrench;
  const L = th.torque_length_m;
  const dist = new Array(n);
  for (let k = 0; k < n; ++k) {
    const w = measured(k);
    let s = 0;
    for (let i = 0; i < 6; ++i) s += ((w[i] - fd[i]) / (i < 3 ? 1 : L)) ** 2;
    dist[k] = Math.sqrt(s);
  }
  return [
    { series: { label: '|f − f_d|', stroke: '#ff7f0e', width: 1.5 }, values: dist },
    { series: { label: 'h1 (contact)', stroke: '#222', dash: [6, 4], width: 1 }, value: th.contact_threshold_n },
    { series: { label: 'h2 (success)', stroke: '#ff7f0e', dash: [6, 4], width: 1 }, value: th.success_threshold_n },
  ];
}

/// The trial from above, in millimetres around the ring's true centre: the hole's clearance, the calibration
/// probes, the attempt points (numbered), the policy's predicted corrections, and the peg now.
export class TopView {
  constructor(container, rec) {
    this.rec = rec;
    const trial = rec.header.trial;
    const ring = rec.header.bodies.find((b) => b.shape === 'ring');
    const tool = rec.header.bodies.find((b) => b.name === 'tool');
    this.centre = trial.ring_center_m;
    const mm = (p) => [(p[0] - this.centre[0]) * 1e3, -(p[1] - this.centre[1]) * 1e3];  // y up on screen
    const R = 9;
    const svg = el('svg', { viewBox: `${-R} ${-R} ${2 * R} ${2 * R}`, class: 'topview' }, container);
    el('circle', { cx: 0, cy: 0, r: 0.5 * ((ring?.inner_diameter_m ?? 0.04) - (tool?.diameter_m ?? 0.038)) * 1e3, class: 'clearance' }, svg);
    for (let r = 1; r <= 5; ++r) el('circle', { cx: 0, cy: 0, r, class: 'grid' }, svg);
    el('line', { x1: -0.6, y1: 0, x2: 0.6, y2: 0, class: 'centre' }, svg);
    el('line', { x1: 0, y1: -0.6, x2: 0, y2: 0.6, class: 'centre' }, svg);
    for (const probe of rec.header.run_header.calibration ?? []) {
      el('circle', { cx: probe.point_m[0] * 1e3, cy: -probe.point_m[1] * 1e3, r: 0.18, class: 'probe' }, svg);
    }
    this.attempts = trial.attempt_log.map((a, i) => {
      const p = mm(a.point_m);
      if (a.has_prediction) {
        const q = mm([a.point_m[0] + a.prediction_m[0], a.point_m[1] + a.prediction_m[1]]);
        el('line', { x1: p[0], y1: p[1], x2: q[0], y2: q[1], class: 'prediction' }, svg);
        el('circle', { cx: q[0], cy: q[1], r: 0.12, class: 'predicted' }, svg);
      }
      const dot = el('circle', { cx: p[0], cy: p[1], r: 0.28, class: a.detected_success ? 'attempt success' : 'attempt' }, svg);
      el('text', { x: p[0] + 0.35, y: p[1] - 0.3, class: 'attempt-label' }, svg).textContent = String(i + 1);
      return { dot, end: a.end_time_s };
    });
    this.peg = el('circle', { cx: 0, cy: 0, r: 0.35, class: 'peg' }, svg);
    this.legend = 'mm around the true centre (+); grey: calibration probes; numbered: attempts; blue: predicted corrections; circle: clearance';
  }

  show(k, t) {
    const tool = channel(this.rec, k, 'pose:tool', 3);
    this.peg.setAttribute('cx', ((tool[0] - this.centre[0]) * 1e3).toFixed(3));
    this.peg.setAttribute('cy', (-(tool[1] - this.centre[1]) * 1e3).toFixed(3));
    const current = this.attempts.findIndex((a) => t <= a.end);
    this.attempts.forEach((a, i) => a.dot.classList.toggle('current', i === current));
  }
}

/// Mean attempts per insertion with the 95 % band per group (policy), and the paper's Table II as points.
export function resultPanel(container, summary) {
  learningCurve(container, summary);
  return `${summary.experiment ?? ''}: learning curve of ${summary.groups?.length ?? 0} group(s)`;
}
