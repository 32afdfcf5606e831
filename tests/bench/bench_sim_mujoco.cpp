// MuJoCo beside lib/sim on a like peg-ring scene, in one process (built only when CMake finds MuJoCo,
// e.g. Debian's libmujoco-dev). The MuJoCo scene is written from the same WorldSpec: the table top as a plane (MuJoCo's cheapest and
// steadiest table: its cylinder-plane contact is analytic), a free ring
// of `pieces` boxes around the hole on its feet, the flange and peg as one free body driven by the same
// Cartesian impedance as an applied wrench, 1 ms step, contact stiffness and damping of the two materials in
// series (solref in MuJoCo's direct stiffness form), friction of the peg's material, MuJoCo's default solver
// (Newton, up to 100 iterations, tolerance 1e-8). Both are timed at the same press: descend from 3 mm above
// the ring top at the offset, guard at 3 N, hold the set point press_force / k_z below, settle 200 steps.
// Args: offset (µm), press force (N), ring pieces. 3000 µm presses on the ring's face; 500 µm goes in the
// hole and presses on the table.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "peg_press.hpp"
#include "sim/world.hpp"

namespace {

sim::WorldSpec pegRing(int pieces, bool reduce_crescent = true) {
  return sim::loadWorldSpec(std::string(SKILL_SOURCE_DIR) + "/worlds/peg_ring.json",
                            {"ring.pieces=" + std::to_string(pieces),
                             std::string("contact.reduce_crescent=") + (reduce_crescent ? "true" : "false")});
}

double seriesOf(double a, double b) { return a * b / (a + b); }

// The scene as MJCF. Collision bits: 1 table, 2 ring wall, 4 peg, 8 ring feet (the ring's walls touch only the
// peg and its feet only the table, as in lib/sim).
std::string mjcf(const sim::WorldSpec& w) {
  const sim::RingSpec& ring = *w.ring;
  const sim::MaterialSpec& steel = w.materials.at(w.tool.material);
  const sim::MaterialSpec& table_mat = w.materials.at(w.table.material);
  const double k = seriesOf(steel.linear_stiffness_n_per_m, w.materials.at(ring.material).linear_stiffness_n_per_m);
  const double c = seriesOf(steel.linear_damping_n_s_per_m, w.materials.at(ring.material).linear_damping_n_s_per_m);
  const double r_in = ring.inner_diameter_m / 2, r_out = ring.outer_diameter_m / 2, r_mid = (r_in + r_out) / 2;
  const double half_width = M_PI * r_mid / ring.pieces;  // tangential half-size: the boxes tile the annulus
  const double ring_z = w.table.top_z_m + ring.foot_height_m;
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model='peg_ring_like'>\n"
    << "<option timestep='" << w.dt_s << "' gravity='" << w.gravity_m_per_s2.transpose() << "'/>\n"
    << "<default><geom solref='" << -k << " " << -c << "' friction='" << steel.friction << " 0.005 0.0001'/></default>\n"
    << "<worldbody>\n"
    << "<geom type='plane' size='" << w.table.size_m.x() / 2 << " " << w.table.size_m.y() / 2 << " 0.01' pos='"
    << w.table.center_m.x() << " " << w.table.center_m.y() << " " << w.table.top_z_m
    << "' contype='1' conaffinity='12' friction='" << table_mat.friction << " 0.005 0.0001'/>\n"
    << "<body name='ring' pos='" << ring.position_m.x() << " " << ring.position_m.y() << " " << ring_z << "'>\n"
    << "<freejoint/>\n";
  const double piece_mass = ring.mass_kg / ring.pieces;
  for (int i = 0; i < ring.pieces; ++i) {
    const double a = 2 * M_PI * (i + 0.5) / ring.pieces;
    x << "<geom type='box' size='" << (r_out - r_in) / 2 << " " << half_width << " " << ring.height_m / 2
      << "' pos='" << r_mid * std::cos(a) << " " << r_mid * std::sin(a) << " " << ring.height_m / 2
      << "' euler='0 0 " << a << "' mass='" << piece_mass << "' contype='2' conaffinity='4'/>\n";
  }
  for (int i = 0; i < ring.feet; ++i) {
    const double a = 2 * M_PI * (i + 0.5) / ring.feet;
    x << "<geom type='box' size='0.004 0.004 " << ring.foot_height_m / 2 << "' pos='" << r_mid * std::cos(a) << " "
      << r_mid * std::sin(a) << " " << -ring.foot_height_m / 2 << "' mass='1e-4' contype='8' conaffinity='1'/>\n";
  }
  const Eigen::Vector3d f = w.flange.start_position_m;
  x << "</body>\n"
    << "<body name='peg' pos='" << f.transpose() << "'>\n<freejoint/>\n"
    << "<geom type='box' size='" << w.flange.size_m.transpose() / 2 << "' pos='0 0 " << w.flange.size_m.z() / 2
    << "' mass='" << w.flange.mass_kg << "' contype='0' conaffinity='0'/>\n"
    << "<geom type='cylinder' size='" << w.tool.diameter_m / 2 << " " << w.tool.length_m / 2 << "' pos='0 0 "
    << -w.tool.length_m / 2 << "' mass='" << w.tool.mass_kg << "' contype='4' conaffinity='3'/>\n"
    << "</body>\n</worldbody>\n</mujoco>\n";
  return x.str();
}

// A MuJoCo model and data from an MJCF string, through a virtual file.
struct MujocoScene {
  std::unique_ptr<mjModel, void (*)(mjModel*)> model{nullptr, mj_deleteModel};
  std::unique_ptr<mjData, void (*)(mjData*)> data{nullptr, mj_deleteData};
  int peg = -1;
  double mass_kg = 0;

  explicit MujocoScene(const std::string& xml) {
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    if (mj_makeEmptyFileVFS(vfs.get(), "scene.xml", static_cast<int>(xml.size())) != 0)
      throw std::runtime_error("MuJoCo VFS");
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), "scene.xml")], xml.data(), xml.size());
    char error[1000] = "";
    model.reset(mj_loadXML("scene.xml", vfs.get(), error, sizeof error));
    mj_deleteVFS(vfs.get());
    if (!model) throw std::runtime_error(std::string("MuJoCo: ") + error);
    data.reset(mj_makeData(model.get()));
    peg = mj_name2id(model.get(), mjOBJ_BODY, "peg");
    mass_kg = model->body_mass[peg];
  }
};

// The flange's Cartesian impedance towards (target, upright) plus gravity compensation, as the body's
// applied wrench (at its centre of mass), with lib/sim's law (impedance_law.hpp): the spring explicit and
// the damper as the exact decay of the velocity over the step, m v (1 - exp(-h D / m)) / h, which an
// explicit damper on the peg's small inertia (h D / I ~ 4) would not survive.
void impedance(MujocoScene& s, const sim::WorldSpec& w, const Eigen::Vector3d& target) {
  const mjData* d = s.data.get();
  const double h = w.dt_s;
  const int qv = s.model->jnt_dofadr[s.model->body_jntadr[s.peg]];
  const Eigen::Map<const Eigen::Vector3d> p(d->xpos + 3 * s.peg), v(d->qvel + qv), omega_body(d->qvel + qv + 3);
  const Eigen::Quaterniond q(d->xquat[4 * s.peg], d->xquat[4 * s.peg + 1], d->xquat[4 * s.peg + 2],
                             d->xquat[4 * s.peg + 3]);
  const Eigen::AngleAxisd aa(q);
  const Eigen::Vector3d rot = aa.angle() * aa.axis();
  const Eigen::Vector3d omega = q.toRotationMatrix() * omega_body;  // a free joint's angular velocity is local
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Ri(d->ximat + 9 * s.peg);
  const Eigen::Map<const Eigen::Vector3d> principal(s.model->body_inertia + 3 * s.peg);
  const Eigen::Matrix3d inertia = Ri * principal.asDiagonal() * Ri.transpose();
  Eigen::Vector3d force = -s.mass_kg * w.gravity_m_per_s2, torque = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const double m = s.mass_kg, I = inertia(i, i);
    force(i) += w.impedance.stiffness_n_per_m(i) * (target(i) - p(i)) -
                m * v(i) * (1 - std::exp(-h * w.impedance.damping_n_s_per_m(i) / m)) / h;
    torque(i) = -w.impedance.stiffness_nm_per_rad(i) * rot(i) -
                I * omega(i) * (1 - std::exp(-h * w.impedance.damping_nm_s_per_rad(i) / I)) / h;
  }
  for (int i = 0; i < 3; ++i) {
    s.data->xfrc_applied[6 * s.peg + i] = force(i);
    s.data->xfrc_applied[6 * s.peg + 3 + i] = torque(i);
  }
}

double pegContactForce(const MujocoScene& s) {
  double total = 0;
  for (int i = 0; i < s.data->ncon; ++i) {
    const mjContact& con = s.data->contact[i];
    if (s.model->geom_bodyid[con.geom1] != s.peg && s.model->geom_bodyid[con.geom2] != s.peg) continue;
    mjtNum f[6];
    mj_contactForce(s.model.get(), s.data.get(), i, f);
    total += f[0];
  }
  return total;
}

// The guarded press of peg_press.hpp in MuJoCo; returns the final set point.
Eigen::Vector3d mujocoPress(MujocoScene& s, const sim::WorldSpec& w, double offset_m, double press_force_n) {
  const double tip_below_flange = w.tool.length_m;
  const double ring_top = w.table.top_z_m + w.ring->foot_height_m + w.ring->height_m;
  Eigen::Vector3d target(w.ring->position_m.x() + offset_m, w.ring->position_m.y(), ring_top + 0.003 + tip_below_flange);
  const int qp = s.model->jnt_qposadr[s.model->body_jntadr[s.peg]];
  for (int i = 0; i < 3; ++i) s.data->qpos[qp + i] = target(i);
  mj_forward(s.model.get(), s.data.get());
  long long steps = 0, contact = -1;
  while (contact < 0 || steps - contact < 200) {
    if (contact < 0) target.z() -= 0.08 * w.dt_s;
    impedance(s, w, target);
    mj_step(s.model.get(), s.data.get());
    ++steps;
    if (contact < 0 && pegContactForce(s) > 3.0) {
      contact = steps;
      target.z() = s.data->xpos[3 * s.peg + 2] - press_force_n / w.impedance.stiffness_n_per_m.z();
    }
    if (steps > 3000) break;
  }
  return target;
}

void BM_MujocoPegPressed(benchmark::State& state) {
  const sim::WorldSpec w = pegRing(static_cast<int>(state.range(2)));
  MujocoScene s(mjcf(w));
  const Eigen::Vector3d target =
      mujocoPress(s, w, 1e-6 * static_cast<double>(state.range(0)), static_cast<double>(state.range(1)));
  for (auto _ : state) {
    impedance(s, w, target);
    mj_step(s.model.get(), s.data.get());
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["contacts"] = s.data->ncon;
  state.counters["press_n"] = pegContactForce(s);
  state.counters["tip_z_mm"] = 1e3 * (s.data->xpos[3 * s.peg + 2] - w.tool.length_m);
}

// A fourth argument 1 carries a landed crescent on its moments (contact.reduce_crescent, the world's default);
// 0 on all 32 of its patch points, as before the reduction.
void BM_OursPegPressed(benchmark::State& state) {
  sim::World world(pegRing(static_cast<int>(state.range(2)), state.range(3) != 0), 1);
  bench::guardedPress(world, 1e-6 * static_cast<double>(state.range(0)), static_cast<double>(state.range(1)), 200);
  for (auto _ : state) world.step();
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  std::vector<sim::ContactForce> contacts;
  world.appendContactForces(contacts);
  state.counters["contacts"] = static_cast<double>(contacts.size());
  state.counters["press_n"] = world.sensorWrench()(2);
  state.counters["tip_z_mm"] = 1e3 * world.toolTipPose().translation().z();
}

}  // namespace

// Interleaved per case so that both see the same machine load.
BENCHMARK(BM_OursPegPressed)
    ->Args({3000, 6, 64, 0})
    ->Args({3000, 6, 64, 1})
    ->Args({500, 6, 64, 0})
    ->Args({500, 6, 64, 1})
    ->Args({3000, 6, 32, 0})
    ->Args({3000, 6, 32, 1})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MujocoPegPressed)->Args({3000, 6, 64})->Args({500, 6, 64})->Args({3000, 6, 32})->Unit(benchmark::kMicrosecond);
