// Pose arithmetic for the viewer tests, independent of the page's code. Poses are [x y z qx qy qz qw].
// compose(a, b) is a·b, angle(qa, qb) the rotation between two quaternions.
export const qmul = (a, b) => [a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1], a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
  a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3], a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]];
export const rotate = (q, v) => qmul(qmul(q, [...v, 0]), [-q[0], -q[1], -q[2], q[3]]).slice(0, 3);
export const compose = (a, b) => [...rotate(a.slice(3), b.slice(0, 3)).map((v, i) => v + a[i]), ...qmul(a.slice(3), b.slice(3))];
// (atan2 of the relative rotation's parts: acos of the dot product loses half the digits near 1, and the
// recorded quaternions are float32.)
export const angle = (qa, qb) => {
  const r = qmul([-qa[0], -qa[1], -qa[2], qa[3]], qb);
  return 2 * Math.atan2(Math.hypot(r[0], r[1], r[2]), Math.abs(r[3]));
};
// A joint's motion at q, and the forward kinematics of a recording header's chain (layout:
// lib/tasks/include/tasks/recording/scene.hpp): every chain link's world pose by body name at joint positions q.
const motion = (j, q) => {
  const a = j.axis, s = Math.sin(q / 2);
  if (j.type === 'revolute') return [0, 0, 0, a[0] * s, a[1] * s, a[2] * s, Math.cos(q / 2)];
  return j.type === 'prismatic' ? [a[0] * q, a[1] * q, a[2] * q, 0, 0, 0, 1] : [0, 0, 0, 0, 0, 0, 1];
};
export const chainPoses = (chain, q) => {
  const at = { [chain.base]: chain.base_pose };
  for (const j of chain.joints) at[j.child] = compose(compose(at[j.parent], j.origin), motion(j, j.index >= 0 ? q[j.index] : 0));
  return at;
};
export const inverse = (p) => {
  const q = [-p[3], -p[4], -p[5], p[6]];
  return [...rotate(q, p.slice(0, 3)).map((v) => -v), ...q];
};
