// The behavior tree drawn with the paper's Table I symbols (Sequence →, Selector/Fallback ?, Parallel ⇉,
// Action □, Condition ○), each node filled by its status at the current time.
import { el } from './svg.js';

const FILL = { IDLE: '#e6e8eb', RUNNING: '#ffd24d', SUCCESS: '#6cc070', FAILURE: '#e5605a' };
const SYMBOL = { Sequence: '→', ReactiveSequence: '→', SequenceWithMemory: '→', Fallback: '?', ReactiveFallback: '?', Parallel: '⇉' };
const STATUS_NAMES = ['IDLE', 'RUNNING', 'SUCCESS', 'FAILURE'];

export class TreeView {
  constructor(container) {
    this.container = container;
  }

  load(tree) {
    this.container.textContent = '';
    const nodes = tree.nodes;
    const children = nodes.map(() => []);
    for (const n of nodes) if (n.parent >= 0) children[n.parent].push(n.uid);
    // Leaves get consecutive columns, parents sit over the middle of their children.
    const x = new Array(nodes.length), depth = new Array(nodes.length);
    let column = 0, maxDepth = 0;
    const place = (uid, d) => {
      depth[uid] = d;
      maxDepth = Math.max(maxDepth, d);
      if (children[uid].length === 0) { x[uid] = column++; return; }
      for (const c of children[uid]) place(c, d + 1);
      x[uid] = (x[children[uid][0]] + x[children[uid].at(-1)]) / 2;
    };
    place(0, 0);
    const W = 118, H = 64, w = 104, h = 30;
    const svg = el('svg', { viewBox: `-4 -4 ${column * W + 8} ${(maxDepth + 1) * H + 8}`, class: 'tree' }, this.container);
    const cx = (uid) => x[uid] * W + W / 2, cy = (uid) => depth[uid] * H + h / 2;
    for (const n of nodes)
      for (const c of children[n.uid])
        el('line', { x1: cx(n.uid), y1: cy(n.uid) + h / 2, x2: cx(c), y2: cy(c) - h / 2, class: 'edge' }, svg);
    this.shapes = [];
    for (const n of nodes) {
      const g = el('g', { 'data-uid': n.uid, 'data-status': 'IDLE', class: 'node' }, svg);
      const title = el('title', {}, g);
      title.textContent = `${n.id} "${n.name}" (${n.category})`;
      let shape;
      const symbol = SYMBOL[n.id];
      if (n.category === 'Condition') {
        shape = el('ellipse', { cx: cx(n.uid), cy: cy(n.uid), rx: w / 2, ry: h / 2 }, g);
      } else if (n.category === 'Control' && symbol) {
        shape = el('rect', { x: cx(n.uid) - 18, y: cy(n.uid) - h / 2, width: 36, height: h, rx: 3 }, g);
      } else {
        shape = el('rect', { x: cx(n.uid) - w / 2, y: cy(n.uid) - h / 2, width: w, height: h }, g);
      }
      const label = el('text', { x: cx(n.uid), y: cy(n.uid) + 4, 'text-anchor': 'middle', class: symbol ? 'symbol' : 'label' }, g);
      label.textContent = symbol && n.category === 'Control' ? symbol : n.name.replace(/_/g, ' ');
      if (symbol && n.category === 'Control') {
        const name = el('text', { x: cx(n.uid) + 22, y: cy(n.uid) - 6, class: 'control-name' }, g);
        name.textContent = n.name.replace(/_/g, ' ');
      }
      this.shapes.push({ g, shape, last: -1 });
    }
  }

  show(statuses) {
    for (let uid = 0; uid < this.shapes.length; ++uid) {
      const s = this.shapes[uid];
      if (s.last === statuses[uid]) continue;
      s.last = statuses[uid];
      const name = STATUS_NAMES[statuses[uid]];
      s.g.setAttribute('data-status', name);
      s.shape.setAttribute('fill', FILL[name]);
    }
  }

  /// What the panel shows, read back from the DOM (for the test hook).
  displayed() {
    return this.shapes.map((s) => s.g.getAttribute('data-status'));
  }
}
