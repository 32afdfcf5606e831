// The replay page of `harness view`. The page's data (recorded trials, the result's summary) is a JSON
// block that the harness writes into the page; everything here runs offline from the file.
import { base64ToBytes, decodeRecording, frameAt, statusesAt, STATUS } from './recording.js';
import { SceneView } from './scene.js';
import { TreeView } from './tree.js';
import { ForceChart } from './charts.js';
import { moduleForTask, moduleForSummary, moduleList } from './task_modules.js';

const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 4];
const $ = (id) => document.getElementById(id);

class Viewer {
  constructor(data) {
    this.data = data;
    this.scene = new SceneView($('scene'));
    this.tree = new TreeView($('tree'));
    this.force = new ForceChart($('force'));
    this.t = 0;
    this.playing = false;
    this.speed = 1;
    this.dirty = true;
    this.rafTimes = null;
    const picker = $('trial');
    for (const trial of data.trials) {
      const o = document.createElement('option');
      o.value = trial.id;
      o.textContent = moduleForTask(trial.task).pickerLabel(trial);
      picker.appendChild(o);
    }
    picker.addEventListener('change', () => this.loadTrial(picker.value));
    for (const s of SPEEDS) {
      const o = document.createElement('option');
      o.value = s;
      o.textContent = `${s}×`;
      $('speed').appendChild(o);
    }
    $('speed').value = '1';
    $('speed').addEventListener('change', () => { this.speed = Number($('speed').value); });
    $('play').addEventListener('click', () => this.toggle());
    $('slider').addEventListener('input', () => this.seek(Number($('slider').value) / 1000 * this.duration()));
    window.addEventListener('keydown', (e) => this.key(e));
    // The result's panel, drawn by the module of its summary's kind, if that module has one.
    const resultModule = moduleForSummary(data.summary);
    if (resultModule) {
      $('result-title').textContent = resultModule.resultPanel($('curve'), data.summary);
    } else {
      $('result').hidden = true;
    }
    if (data.trials.length > 0) this.loadTrial(data.initial ?? data.trials[0].id);
    else $('trial-panel').textContent = 'This result has no recorded trial: run `harness run ... --record first:1`.';
    this.last = performance.now();
    requestAnimationFrame((now) => this.frame(now));
  }

  loadTrial(id) {
    const trial = this.data.trials.find((x) => x.id === id);
    if (!trial) throw new Error(`no recorded trial '${id}'`);
    if (!trial.rec) trial.rec = decodeRecording(base64ToBytes(trial.data));
    this.current = trial;
    this.rec = trial.rec;
    $('trial').value = id;
    const h = this.rec.header;
    this.module = moduleForTask(h.task);
    $('trial-info').textContent = `${this.module.trialInfo(h)} · ${h.frame_count} frames at ${h.rate_hz} Hz`;
    this.scene.load(this.rec, this.module);
    this.tree.load(h.tree);
    this.force.load(this.rec, this.module);
    this.loadTopView();
    this.seek(0);
  }

  // The task's view from above, with its legend under it.
  loadTopView() {
    const container = $('top');
    container.textContent = '';
    this.top = new this.module.TopView(container, this.rec);
    const legend = document.createElement('div');
    legend.className = 'topview-legend';
    legend.textContent = this.top.legend ?? '';
    container.appendChild(legend);
  }

  duration() { return this.rec ? this.rec.times[this.rec.times.length - 1] : 0; }

  seek(t) {
    this.t = Math.min(Math.max(0, t), this.duration());
    this.dirty = true;
  }

  toggle() {
    if (!this.playing && this.t >= this.duration()) this.t = 0;
    this.playing = !this.playing;
    $('play').textContent = this.playing ? '❚❚ pause' : '▶ play';
  }

  key(e) {
    if (e.target instanceof HTMLSelectElement) return;
    const step = 1 / (this.rec?.header.rate_hz ?? 100);
    if (e.code === 'Space') { this.toggle(); e.preventDefault(); }
    else if (e.code === 'ArrowRight') { this.seek(this.t + (e.shiftKey ? 10 : 1) * step); e.preventDefault(); }
    else if (e.code === 'ArrowLeft') { this.seek(this.t - (e.shiftKey ? 10 : 1) * step); e.preventDefault(); }
    else if (e.code === 'ArrowUp' || e.code === 'ArrowDown') {
      const i = SPEEDS.indexOf(this.speed) + (e.code === 'ArrowUp' ? 1 : -1);
      this.speed = SPEEDS[Math.min(SPEEDS.length - 1, Math.max(0, i))];
      $('speed').value = String(this.speed);
      e.preventDefault();
    }
  }

  frame(now) {
    const dt = Math.min(0.1, (now - this.last) / 1000);
    this.last = now;
    if (this.playing && this.rec) {
      this.t += dt * this.speed;
      if (this.t >= this.duration()) { this.t = this.duration(); this.toggle(); }
      this.dirty = true;
    }
    // Draw only what changed: a paused page costs nothing per frame.
    if (this.dirty && this.rec) {
      this.update();
      this.scene.render();
    }
    if (this.rafTimes) this.rafTimes.push(now);
    requestAnimationFrame((n) => this.frame(n));
  }

  update() {
    this.dirty = false;
    const k = frameAt(this.rec, this.t);
    this.k = k;
    this.scene.show(k);
    this.tree.show(statusesAt(this.rec.header.tree, this.t));
    this.force.show(this.t);
    this.top.show(k, this.t);
    $('slider').value = String(Math.round(1000 * this.t / Math.max(1e-9, this.duration())));
    $('clock').textContent = `t = ${this.t.toFixed(3)} s / ${this.duration().toFixed(2)} s`;
  }
}

// The test hook: what the page shows, read back by tests/viewer (headless Chromium).
function installHook(viewer) {
  window.viewer = {
    ready: true,
    trials: () => viewer.data.trials.map((t) => t.id),
    /// The task modules bundled into the page (viewer/src/tasks/*.js) and the current trial's.
    taskModules: () => moduleList(),
    currentTask: () => viewer.module?.task,
    loadTrial: (id) => { viewer.loadTrial(id); viewer.update(); return viewer.current.id; },
    seek: (t) => { viewer.seek(t); viewer.update(); viewer.scene.render(); return viewer.t; },
    time: () => viewer.t,
    duration: () => viewer.duration(),
    frameIndex: () => viewer.k,
    play: () => { if (!viewer.playing) viewer.toggle(); },
    pause: () => { if (viewer.playing) viewer.toggle(); },
    bodies: () => viewer.scene.bodies.children.map((m) => m.name),
    /// How many meshes draw each body (an arm link: one per collision primitive).
    meshCounts: () => Object.fromEntries(viewer.scene.bodies.children.map((m) => {
      let n = 0;
      m.traverse((o) => { if (o.isMesh) ++n; });
      return [m.name, n];
    })),
    bodyPose: (name) => viewer.scene.pose(name),
    /// World pose of the i-th mesh drawing a body (an arm link's i-th collision primitive).
    meshPose: (name, i) => viewer.scene.pose(name, i),
    treeStatuses: () => viewer.tree.displayed(),
    statusNames: STATUS,
    webgl: () => !!viewer.scene.renderer.getContext(),
    resizes: () => viewer.scene.resizes,
    /// Milliseconds per call of each part of a frame, averaged over n frames of the trial (for benchmarks).
    profile: (n) => {
      const parts = {
        scene: (k) => viewer.scene.show(k), render: () => viewer.scene.render(),
        tree: (k, t) => viewer.tree.show(statusesAt(viewer.rec.header.tree, t)), force: (k, t) => viewer.force.show(t),
        top: (k, t) => viewer.top.show(k, t),
      };
      const out = {};
      for (const [name, f] of Object.entries(parts)) {
        const t0 = performance.now();
        for (let i = 0; i < n; ++i) {
          const k = Math.floor((i / n) * viewer.rec.times.length);
          f(k, viewer.rec.times[k]);
        }
        out[name] = (performance.now() - t0) / n;
      }
      return out;
    },
    /// Plays for `ms` and reports the requestAnimationFrame rate.
    measureFps: (ms) => new Promise((resolve) => {
      viewer.rafTimes = [];
      viewer.seek(0);
      window.viewer.play();
      setTimeout(() => {
        const times = viewer.rafTimes;
        viewer.rafTimes = null;
        window.viewer.pause();
        const span = (times.at(-1) - times[0]) / 1000;
        resolve({ frames: times.length, seconds: span, fps: (times.length - 1) / Math.max(1e-9, span) });
      }, ms);
    }),
  };
}

const data = JSON.parse(document.getElementById('viewer-data').textContent);
installHook(new Viewer(data));
