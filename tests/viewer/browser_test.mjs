// Opens a `harness view` page in headless Chromium and checks it against the files it was made from:
//   * no JavaScript error or console error;
//   * the scene holds the recorded trial's bodies;
//   * seeking to a recorded frame's time puts the peg at the recorded pose (<= 0.1 mm), for several frames,
//     and every other moving body (an arm's links, each collision primitive at its origin in the link) too;
//   * an arm recording stores joint positions and the chain, not link poses: the page's links are where this
//     test's own forward kinematics of the recorded joint positions puts them (<= 0.01 mm), and the tool,
//     recorded as a body of its own, keeps one pose in the flange link's frame so computed (the kinematics
//     agree with the physics); a recording in the older layout (link poses) is drawn at its poses;
//   * the bodies that never move (the table, an arm's base) are where the header puts them;
//   * the tree panel shows, at those times, the statuses the trial's .btlog (the C++ tick trace) gives;
//   * a screenshot of the page, and of the 3-D canvas alone, is not blank;
// and reports the requestAnimationFrame rate while the trial plays.
// Usage: node browser_test.mjs CHROMIUM PAGE.html RESULT_DIR SCREENSHOT.png
import { readFileSync, writeFileSync, readdirSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { inflateSync } from 'node:zlib';
import { launchChromium } from './cdp.mjs';
import { decodePng, colourStats } from './png.mjs';
import { angle, chainPoses, compose, inverse } from './poses.mjs';

const [chromium, page, resultDir, screenshot] = process.argv.slice(2);
const failures = [];
const check = (ok, what) => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures.push(what);
};

function readRecording(path) {
  const b = readFileSync(path);
  const h = b.readUInt32LE(8);
  const header = JSON.parse(b.toString('utf8', 12, 12 + h));
  const offsets = {};
  let stride = 0;
  for (const c of header.channels) { offsets[c.name] = stride; stride += c.size; }
  // Deflated; the frames stored column by column, byte plane by byte plane (trial_recording.hpp).
  const raw = inflateSync(b.subarray(12 + h));
  const frames = new Float32Array(header.frame_count * stride), bytes = new Uint8Array(frames.buffer);
  let at = 0;
  for (let byte = 0; byte < 4; ++byte)
    for (let c = 0; c < stride; ++c)
      for (let r = 0; r < header.frame_count; ++r) bytes[4 * (r * stride + c) + byte] = raw[at++];
  return { header, stride, offsets, frames, at: (k, name, n) => Array.from(frames.subarray(k * stride + offsets[name], k * stride + offsets[name] + n)) };
}

function readBtlog(path) {
  const b = readFileSync(path);
  if (b.toString('latin1', 0, 18) !== 'BTCPP4-FileLogger2') throw new Error(`${path}: not a FileLogger2 log`);
  const xmlSize = b.readUInt32LE(19);
  const records = [];
  for (let at = 23 + xmlSize + 8; at + 9 <= b.length; at += 9)
    records.push({ t_us: b.readUIntLE(at, 6), uid: b.readUInt16LE(at + 6), status: b[at + 8] });
  return records;
}

const names = ['IDLE', 'RUNNING', 'SUCCESS', 'FAILURE'];
function btlogStatuses(records, nodes, t) {
  const status = new Array(nodes).fill('IDLE');
  for (const r of records) if (r.t_us <= t * 1e6 + 0.5) status[r.uid - 1] = names[r.status];
  return status;
}

const poseError = (drawn, want) => ({
  m: Math.hypot(...drawn.position.map((v, i) => v - want[i])), rad: angle(drawn.quaternion, want.slice(3, 7)),
});

const runs = join(resultDir, 'runs');
const recFile = readdirSync(runs).filter((f) => f.endsWith('.rec')).sort()[0];
const rec = readRecording(join(runs, recFile));
const chain = rec.header.chain;
const dof = chain ? chain.joints.filter((j) => j.index >= 0).length : 0;
// Expected pose of a moving body at frame k: recorded, or for an arm link from the recorded joint positions.
const expectedPose = (k, name) => (chain && !(`pose:${name}` in rec.offsets) ? chainPoses(chain, rec.at(k, chain.channel, dof))[name] : rec.at(k, `pose:${name}`, 7));
const btlog = readBtlog(join(runs, recFile.replace(/\.rec$/, '.btlog')));
const trialId = `${recFile.replace(/\.i\d+\.rec$/, '')}:${Number(recFile.match(/\.i(\d+)\.rec$/)[1])}`;

const browser = launchChromium(chromium, ['--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-gpu-compositing',
  '--enable-logging=stderr', '--v=0', '--window-size=1400,1100', '--hide-scrollbars', '--no-first-run',
  `--user-data-dir=${resolve(screenshot, '..', 'chromium-profile')}`, 'about:blank']);
const errors = [];
const timeout = setTimeout(() => { console.log('FAIL timed out'); process.exit(1); }, 120000);
try {
  const { targetId } = await browser.send('Target.createTarget', { url: 'about:blank' });
  const { sessionId } = await browser.send('Target.attachToTarget', { targetId, flatten: true });
  const send = (m, p) => browser.send(m, p, sessionId);
  browser.on((msg) => {
    if (msg.sessionId !== sessionId) return;
    if (msg.method === 'Runtime.exceptionThrown') errors.push(msg.params.exceptionDetails.exception?.description ?? msg.params.exceptionDetails.text);
    if (msg.method === 'Runtime.consoleAPICalled' && (msg.params.type === 'error' || msg.params.type === 'assert'))
      errors.push(msg.params.args.map((a) => a.value ?? a.description).join(' '));
    if (msg.method === 'Log.entryAdded' && msg.params.entry.level === 'error') errors.push(msg.params.entry.text);
  });
  await send('Runtime.enable');
  await send('Log.enable');
  await send('Page.enable');
  await send('Emulation.setDeviceMetricsOverride', { width: 1400, height: 1100, deviceScaleFactor: 1, mobile: false });
  await send('Page.navigate', { url: 'file://' + resolve(page) });
  const evaluate = async (expr) => {
    const r = await send('Runtime.evaluate', { expression: expr, awaitPromise: true, returnByValue: true });
    if (r.exceptionDetails) throw new Error(`${expr}: ${r.exceptionDetails.exception?.description ?? r.exceptionDetails.text}`);
    return r.result.value;
  };
  let ready = false;
  for (let i = 0; i < 200 && !ready; ++i) {
    ready = await evaluate('!!(window.viewer && window.viewer.ready)');
    if (!ready) await new Promise((r) => setTimeout(r, 100));
  }
  check(ready, 'the page sets up window.viewer');
  if (!ready) throw new Error('no viewer');
  check(await evaluate('window.viewer.webgl()'), 'a WebGL context');
  const trials = await evaluate('window.viewer.trials()');
  console.log(`     ${trials.length} trial(s) in the page; checking ${trialId}`);
  check(trials.includes(trialId), `the trial picker lists ${trialId}`);
  await evaluate(`window.viewer.loadTrial(${JSON.stringify(trialId)})`);
  // The page's task-specific parts come from one module per task (viewer/src/tasks/*.js), found by the build.
  const modules = await evaluate('window.viewer.taskModules()');
  const taskFiles = readdirSync(new URL('../../viewer/src/tasks/', import.meta.url)).filter((f) => f.endsWith('.js')).sort();
  check(JSON.stringify(modules.map((m) => m.file).sort()) === JSON.stringify(taskFiles),
    `the page bundles every module of viewer/src/tasks (${taskFiles.join(', ')}); page: ${modules.map((m) => m.file).join(', ')}`);
  check(new Set(modules.map((m) => m.task)).size === modules.length, 'no two task modules claim the same task');
  check(await evaluate('window.viewer.currentTask()') === rec.header.task,
    `the trial is drawn by the module of its recording's task '${rec.header.task}'`);
  const topLegend = await evaluate(`document.querySelector('#top .topview-legend')?.textContent ?? ''`);
  check(topLegend.length > 0 && (await evaluate(`document.querySelectorAll('#top svg').length`)) === 1,
    'the task module drew one top view, with its legend');

  const expected = rec.header.bodies.map((b) => b.name).sort();
  const bodies = (await evaluate('window.viewer.bodies()')).sort();
  check(JSON.stringify(bodies) === JSON.stringify(expected), `the scene holds the recorded bodies (${expected.join(', ')}); page: ${bodies.join(', ')}`);

  const n = rec.header.frame_count, nodes = rec.header.tree.nodes.length;
  const isArmLink = (b) => b.name.startsWith('link:') && !b.pose;
  const moving = rec.header.bodies.filter((b) => `pose:${b.name}` in rec.offsets || (chain && isArmLink(b)));
  if (chain) {
    const stored = rec.header.bodies.filter((b) => `pose:${b.name}` in rec.offsets && isArmLink(b));
    check(stored.length === 0 && rec.header.channels.find((c) => c.name === chain.channel)?.size === dof && dof > 0 &&
      chain.joints.map((j) => j.child).sort().join() === rec.header.bodies.filter(isArmLink).map((b) => b.name).sort().join(),
      `the arm recording stores ${dof} joint positions per frame and no link pose; its chain names the ${chain.joints.length} moving links`);
    // The tool is a body of its own, held on the flange link by the physics: in the flange frame that the
    // kinematics give, it stays put while the arm moves (a wrong joint sign or origin would swing it by
    // centimetres), up to the give of Bullet's fixed joint under the press (0.1 mm on cobot6, 0.4 mm on
    // ur5_mesh).
    const flange = chain.joints[chain.joints.length - 1].child;
    let spread = { m: 0, rad: 0 }, first = null, travel = 0;
    for (let k = 0; k < n; k += Math.max(1, Math.floor(n / 200))) {
      const inFlange = compose(inverse(expectedPose(k, flange)), rec.at(k, 'pose:tool', 7));
      first ??= inFlange;
      travel = Math.max(travel, Math.hypot(...rec.at(k, 'pose:tool', 3).map((v, i) => v - rec.at(0, 'pose:tool', 3)[i])));
      const e = poseError({ position: inFlange.slice(0, 3), quaternion: inFlange.slice(3) }, first);
      spread = { m: Math.max(spread.m, e.m), rad: Math.max(spread.rad, e.rad) };
    }
    check(travel > 0.01 && spread.m <= 1e-3 && spread.rad <= 2e-3,
      `the recorded tool keeps its pose in the kinematics' flange frame while it travels ${(travel * 1e3).toFixed(0)} mm: ` +
      `within ${(spread.m * 1e3).toFixed(4)} mm, ${(spread.rad * 1e3).toFixed(4)} mrad`);
  }
  const links = rec.header.bodies.filter((b) => b.name.startsWith('link:'));
  if (links.length) {
    const counts = await evaluate('window.viewer.meshCounts()');
    const drawn = links.every((b) => counts[b.name] === b.parts.length);
    check(drawn && links.some((b) => b.parts.length > 0),
      `each of the arm's ${links.length} links is drawn by one mesh per collision primitive (${links.map((b) => counts[b.name]).join(' ')})`);
    const hulls = links.flatMap((b) => b.parts.filter((p) => p.shape === 'hull'));
    if (hulls.length) {
      const sizes = hulls.map((p) => p.vertices_m.length / 3);
      check(sizes.every((v) => v >= 4 && v <= 48), `the header holds each of the ${hulls.length} mesh hulls as 4 to 48 vertices (${sizes.join(' ')})`);
    }
  }
  for (const b of rec.header.bodies.filter((b) => b.pose)) {
    const e = poseError(await evaluate(`window.viewer.bodyPose(${JSON.stringify(b.name)})`), b.pose);
    check(e.m <= 1e-6 && e.rad <= 1e-6, `${b.name} never moves: drawn at the header's pose (${(e.m * 1e3).toFixed(4)} mm, ${(e.rad * 1e3).toFixed(4)} mrad)`);
  }
  let moved = 0;
  const worst = { m: 0, rad: 0, body: '' };
  for (const k of [0, Math.floor(n / 3), Math.floor(n / 2), Math.floor((2 * n) / 3), n - 1]) {
    const t = rec.frames[k * rec.stride];
    await evaluate(`window.viewer.seek(${t})`);
    const pose = await evaluate(`window.viewer.bodyPose('tool')`);
    const want = rec.at(k, 'pose:tool', 3);
    const err = Math.hypot(...pose.position.map((v, i) => v - want[i]));
    check(err <= 1e-4, `t = ${t.toFixed(3)} s (frame ${k}): peg at the recorded pose, error ${(err * 1e3).toFixed(4)} mm`);
    if (Math.hypot(...want.map((v, i) => v - rec.at(0, 'pose:tool', 3)[i])) > 1e-3) ++moved;
    // Every moving body, and each mesh of a compound at its primitive's origin in the body.
    for (const b of moving) {
      const recorded = expectedPose(k, b.name);
      const targets = b.shape === 'compound' ? b.parts.map((p, i) => [i, compose(recorded, p.origin)]) : [[undefined, recorded]];
      for (const [i, wantPose] of targets) {
        const e = poseError(await evaluate(`window.viewer.${i === undefined ? 'bodyPose' : 'meshPose'}(${JSON.stringify(b.name)}${i === undefined ? '' : ', ' + i})`), wantPose);
        if (e.m > worst.m || e.rad > worst.rad) Object.assign(worst, { m: Math.max(worst.m, e.m), rad: Math.max(worst.rad, e.rad), body: b.name });
      }
    }
    const shown = await evaluate('window.viewer.treeStatuses()');
    const fromLog = btlogStatuses(btlog, nodes, t);
    check(JSON.stringify(shown) === JSON.stringify(fromLog), `t = ${t.toFixed(3)} s: the tree panel shows the .btlog statuses [${fromLog.join(' ')}]`);
  }
  const tolerance = chain ? 1e-5 : 1e-4;  // float32 poses, or doubles from float32 joint positions
  check(worst.m <= tolerance && worst.rad <= tolerance, `all ${moving.length} moving bodies${links.length ? ' (each link primitive at its origin)' : ''} drawn at the ${chain ? 'kinematics\' pose of the recorded joint positions' : 'recorded pose'} in those frames: worst ${(worst.m * 1e3).toFixed(4)} mm, ${(worst.rad * 1e3).toFixed(4)} mrad${worst.body ? ' (' + worst.body + ')' : ''}`);
  check(moved >= 2, 'the peg moves during the trial (the pose check is not trivial)');
  // Around tick times where the tree changes: 0.5 ms before and after, the panel follows the .btlog.
  const ticks = [...new Set(btlog.map((r) => r.t_us))];
  let agree = 0, asked = 0;
  for (let i = 1; i < ticks.length; i += Math.max(1, Math.floor(ticks.length / 8))) {
    for (const t of [ticks[i] / 1e6 - 5e-4, ticks[i] / 1e6 + 5e-4]) {
      await evaluate(`window.viewer.seek(${t})`);
      agree += JSON.stringify(await evaluate('window.viewer.treeStatuses()')) === JSON.stringify(btlogStatuses(btlog, nodes, t)) ? 1 : 0;
      ++asked;
    }
  }
  check(asked >= 8 && agree === asked, `around ${asked / 2} status changes the tree panel shows the .btlog statuses (${agree} of ${asked})`);

  // The screenshot at the hardest press of the trial: the wrench and contact arrows are on.
  let press = 0;
  for (let k = 0, best = -1; k < n; ++k) {
    const f = Math.hypot(...rec.at(k, 'wrench_measured', 3));
    if (f > best) { best = f; press = k; }
  }
  await evaluate(`window.viewer.seek(${rec.frames[press * rec.stride]})`);
  await new Promise((r) => setTimeout(r, 300));
  const shot = Buffer.from((await send('Page.captureScreenshot', { format: 'png' })).data, 'base64');
  writeFileSync(screenshot, shot);
  const rect = await evaluate(`(() => { const r = document.querySelector('#scene canvas').getBoundingClientRect(); return {x: r.x, y: r.y, width: r.width, height: r.height}; })()`);
  const canvas = Buffer.from((await send('Page.captureScreenshot', { format: 'png', clip: { ...rect, scale: 1 } })).data, 'base64');
  // Blank = one colour (a page or a WebGL canvas that drew nothing); drawn = many, none covering it all.
  const pageStats = colourStats(decodePng(shot)), canvasStats = colourStats(decodePng(canvas));
  const drawn = (s) => s.distinct >= 8 && s.dominantShare < 0.9;
  const describe = (s) => `${s.distinct} colours, the commonest on ${(100 * s.dominantShare).toFixed(0)} % of the pixels`;
  check(drawn(pageStats), `the screenshot is not blank (${describe(pageStats)}): ${screenshot}`);
  check(drawn(canvasStats), `the 3-D canvas is not blank (${describe(canvasStats)})`);

  const fps = await evaluate('window.viewer.measureFps(2000)');
  console.log(`     playback: ${fps.fps.toFixed(1)} frames/s (requestAnimationFrame, ${fps.frames} frames in ${fps.seconds.toFixed(2)} s, ${trials.length} trials in the page)`);
  check(errors.length === 0, `no JavaScript error in the console${errors.length ? ': ' + errors.join(' | ') : ''}`);
} catch (e) {
  check(false, `the test ran: ${e.message}`);
  console.log(browser.stderr().split('\n').filter((l) => /ERROR|error/.test(l)).slice(0, 20).join('\n'));
} finally {
  clearTimeout(timeout);
  await browser.close();
}
console.log(failures.length ? `${failures.length} check(s) failed` : 'all checks passed');
process.exit(failures.length ? 1 : 0);
