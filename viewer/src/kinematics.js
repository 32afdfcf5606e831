// An arm's links posed from its joint positions: the recording header's `chain` (lib/tasks
// recording/scene.hpp, armChainJson) and the frames' joint channel, by forward kinematics from the base.
// Poses are [x y z qx qy qz qw], as the recorded ones; the arithmetic is in doubles.

function qmul(a, b) {
  return [
    a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
    a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
    a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
    a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
  ];
}

function rotate(q, v) {
  // v + 2w (u × v) + 2 u × (u × v), u the quaternion's vector part and w its scalar
  const [x, y, z, w] = q;
  const tx = 2 * (y * v[2] - z * v[1]), ty = 2 * (z * v[0] - x * v[2]), tz = 2 * (x * v[1] - y * v[0]);
  return [v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz), v[2] + w * tz + (x * ty - y * tx)];
}

/// a · b for poses.
export function compose(a, b) {
  const p = rotate(a.slice(3, 7), b.slice(0, 3));
  return [a[0] + p[0], a[1] + p[1], a[2] + p[2], ...qmul(a.slice(3, 7), b.slice(3, 7))];
}

/// The joint's motion at position q: a turn about its axis (revolute), a shift along it (prismatic).
function motion(joint, q) {
  const a = joint.axis;
  if (joint.type === 'revolute') {
    const s = Math.sin(q / 2);
    return [0, 0, 0, a[0] * s, a[1] * s, a[2] * s, Math.cos(q / 2)];
  }
  if (joint.type === 'prismatic') return [a[0] * q, a[1] * q, a[2] * q, 0, 0, 0, 1];
  return [0, 0, 0, 0, 0, 0, 1];
}

/// Each joint's child link pose (world) for the joint positions `q`: child = parent · origin · motion(q).
export function linkPoses(chain, q) {
  const poses = { [chain.base]: chain.base_pose };
  return chain.joints.map((j) => {
    const pose = compose(compose(poses[j.parent], j.origin), motion(j, j.index >= 0 ? q[j.index] : 0));
    poses[j.child] = pose;
    return pose;
  });
}

/// A recording that stores joint positions gets a "pose:<link>" channel per chain link, filled from them,
/// so that the page draws it as it draws a recording that stored the link poses (older files do). The
/// frames become doubles, so that the poses keep the precision of the kinematics.
export function addLinkPoseChannels(rec) {
  const chain = rec.header.chain;
  if (!chain) return rec;
  const n = rec.header.frame_count, stride = rec.stride + 7 * chain.joints.length;
  const at = rec.offsets[chain.channel];
  const dof = chain.joints.reduce((m, j) => Math.max(m, j.index + 1), 0);
  const frames = new Float64Array(n * stride);
  for (let k = 0; k < n; ++k) {
    const row = rec.frames.subarray(k * rec.stride, (k + 1) * rec.stride);
    frames.set(row, k * stride);
    const poses = linkPoses(chain, Array.from(row.subarray(at, at + dof)));
    for (let i = 0; i < poses.length; ++i) frames.set(poses[i], k * stride + rec.stride + 7 * i);
  }
  const offsets = { ...rec.offsets };
  chain.joints.forEach((j, i) => { offsets['pose:' + j.child] = rec.stride + 7 * i; });
  return { ...rec, stride, offsets, frames };
}
