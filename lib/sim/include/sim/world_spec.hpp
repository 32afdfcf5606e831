#pragma once
// The static description of a world, parsed from worlds/*.json (kind "world"). Plain data: a World is
// built from it and never changes it. Every field has a key of the same name in the file; see
// lib/sim/README.md for the format and worlds/peg_ring.json for an example.
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/json_file.hpp"
#include "sim/camera_spec.hpp"

namespace sim {
namespace detail {
struct UrdfChain;
}

enum class ContactModel { rigid, linear, hunt_crossley };
/// The tool's shape (world key tool.type): a cylinder along the flange axis (a peg), a box (a wiper pad) or
/// a sphere (a probe tip). Files may still say "peg" and "wiper".
enum class ToolShape { cylinder, box, sphere };

/// Surface and bulk properties of one material. A contact between materials a and b uses
/// friction sqrt(mu_a mu_b), restitution max(e_a, e_b), and stiffnesses combined in series.
struct MaterialSpec {
  double friction = 0.5;
  double restitution = 0.0;
  double linear_stiffness_n_per_m = 4e5;    ///< `linear` model: F = k δ + c δ̇ per contact point
  double linear_damping_n_s_per_m = 2e3;
  double hc_stiffness_n_per_m_pow_n = 4e7;  ///< `hunt_crossley`: F = k δⁿ (1 + α δ̇) per contact point
  double hc_damping_s_per_m = 0.5;          ///< α
};

struct SolverSpec {
  int iterations = 20;
  double erp = 0.2;  ///< `rigid` contacts and joints: fraction of position error corrected per step
  double cfm = 0.0;
  bool split_impulse = true;  ///< `rigid` only; compliant models need the penetration in the velocity solve
};

struct ContactSpec {
  ContactModel model = ContactModel::linear;
  double margin_m = 1e-4;          ///< Bullet collision margin on every shape (≤ 0.2 mm)
  double hc_exponent = 1.5;        ///< n of the Hunt–Crossley law
  double hc_min_penetration_m = 1e-6;  ///< δ floor for the linearised HC stiffness k δⁿ⁻¹
  /// Tool–ring narrow phase: run GJK only on the ring pieces the tool can reach (separating-plane
  /// tests, see lib/sim/README.md); false = Bullet's bounding-box compound algorithm.
  bool prune_ring_pieces = true;
  /// A landed peg's crescent on the ring carried by at most 8 of its points with the crescent's area moments of
  /// order 0-2 (lib/sim/README.md): the same wrench for the linear and rigid laws at a quarter of the solver
  /// rows. Not exact for `hunt_crossley`, so a world of that model never reduces (the file may not ask it to).
  bool reduce_crescent = true;
};

struct TableSpec {
  Eigen::Vector3d size_m{1.0, 1.0, 0.05};
  Eigen::Vector2d center_m{0.5, 0.0};
  double top_z_m = 0.0;  ///< the table's top face; world z = 0 by default
  std::string material = "wood";
};

/// A ring of `pieces` convex annular sectors around a hole, standing on `feet` thin pads.
struct RingSpec {
  double inner_diameter_m = 0.040;
  double outer_diameter_m = 0.070;
  double height_m = 0.020;
  double chamfer_m = 0.0;          ///< 45° chamfer on the hole's top edge
  int pieces = 48;
  int feet = 8;                    ///< pads under the sectors carrying the table contact (see README)
  double foot_height_m = 0.0005;
  double mass_kg = 0.3;            ///< of a free ring (clamped: unused)
  /// Clamped to the table (a static body that nothing moves), as in an assembly fixture; false: a free body
  /// of mass_kg standing on its feet, which a hard landing can shove.
  bool clamped = false;
  std::string material = "steel";
  Eigen::Vector2d position_m{0.5, 0.0};  ///< nominal centre on the table (what the cell layout says)
  double yaw_rad = 0.0;
  double position_jitter_m = 0.0;  ///< true centre = nominal + U(-j, j)² from the seed
  double insertion_depth_m = 0.003;  ///< ground truth: inserted when the tip is this far below the top
};

struct ToolSpec {
  ToolShape type = ToolShape::cylinder;
  double diameter_m = 0.038;                      ///< cylinder; sphere (a probe tip: one contact point)
  double length_m = 0.080;                        ///< cylinder
  /// Peg end face: 0 = flat; R > 0 = a spherical cap of radius R (a crowned end, rim r²/(2R) above
  /// the apex), so the end touches a plane at one point near the axis (see lib/sim/README.md).
  double end_crown_radius_m = 0.0;
  Eigen::Vector3d size_m{0.10, 0.04, 0.01};       ///< box (x, y, thickness)
  double mass_kg = 0.2;
  std::string material = "steel";
};

/// The flange frame is the tool-mount face: origin at its centre, tool hanging along −z.
struct FlangeSpec {
  double mass_kg = 1.0;
  Eigen::Vector3d size_m{0.06, 0.06, 0.02};
  Eigen::Vector3d start_position_m{0.5, 0.0, 0.20};  ///< flange-frame origin at t = 0
};

/// The 6-axis F/T sensor between flange and tool; its frame is the flange frame.
struct SensorSpec {
  double rate_hz = 1000.0;
  double force_noise_std_n = 0.0;
  double torque_noise_std_nm = 0.0;
  Eigen::Matrix<double, 6, 1> bias = Eigen::Matrix<double, 6, 1>::Zero();
  /// The bias drifts as a random walk from `bias` (strain-gauge zero drift): per sample, N(0, σ_w² T) on each
  /// axis, σ_w in N/√s (forces) and N·m/√s (torques); 0 = a constant bias.
  double bias_walk_force_n_per_sqrt_s = 0.0;
  double bias_walk_torque_nm_per_sqrt_s = 0.0;
  double lowpass_cutoff_hz = 0.0;  ///< first-order low-pass; 0 = off
  bool tare = true;                ///< subtract the tool's weight (in the current orientation)
};

/// Cartesian impedance of the flange towards its set point, per axis of the set-point frame.
struct ImpedanceSpec {
  Eigen::Vector3d stiffness_n_per_m{5000, 5000, 5000};
  Eigen::Vector3d damping_n_s_per_m{150, 150, 150};
  Eigen::Vector3d stiffness_nm_per_rad{200, 200, 200};
  Eigen::Vector3d damping_nm_s_per_rad{4, 4, 4};
  bool gravity_compensation = true;  ///< cancels the weight of flange and tool
};

/// Blow-up detection: exceeding any bound throws sim::PhysicsError.
struct SafetySpec {
  double max_speed_m_per_s = 5.0;
  double max_penetration_m = 0.005;
  double max_distance_m = 5.0;  ///< from the world origin
};

/// Small parts scattered on the table (tabletop worlds).
struct PartsSpec {
  int count = 24;
  Eigen::Vector3d size_m{0.015, 0.015, 0.015};
  double mass_kg = 0.01;
  std::string material = "plastic";
  Eigen::Vector2d region_min_m{0.35, -0.15};
  Eigen::Vector2d region_max_m{0.65, 0.15};
};

/// How `harness probe` (sim::runProbe) descends: from `approach_height_m` above the ring top, at
/// `descent_speed_m_per_s`, to a set point `press_depth_m` below the top, then holds for `settle_s`.
struct ProbeSpec {
  double approach_height_m = 0.005;
  double descent_speed_m_per_s = 0.05;
  double press_depth_m = 0.006;
  double settle_s = 0.25;
};

/// An arm from a URDF carrying the flange and the tool (lib/sim/README.md, "Robot arms"). The world's
/// `robot` key: a robot file (kind "robot", path relative to the world file) or the same keys inline.
/// Absent: the free, impedance-driven flange. With it, `flange` gives only the start position and the
/// arm's flange link replaces the flange body; `impedance` is the Cartesian impedance at that link.
struct RobotSpec {
  std::string source;                 ///< the robot file (the world file when inline)
  std::string name;
  std::string urdf;                   ///< resolved path
  std::string base_link;              ///< empty: the URDF's root link
  std::string flange_link;            ///< empty: the end of the chain (it must not branch)
  /// The harness flange frame (tool along −z) in flange_link's frame, roll-pitch-yaw; [π, 0, 0] on a ROS
  /// `tool0`, whose z points towards the tool.
  Eigen::Vector3d flange_rpy_rad{0, 0, 0};
  /// package:// URIs of the URDF's meshes: package name -> directory (resolved against the robot file),
  /// looked up before $ROS_PACKAGE_PATH.
  std::map<std::string, std::string> packages;
  Eigen::Vector3d base_position_m{0, 0, 0};
  double base_yaw_rad = 0;
  std::vector<double> home_joint_positions_rad;  ///< IK seed and null-space posture; empty: zeros
  double controller_rate_hz = 1000;   ///< torque update rate (zero-order hold between updates)
  int latency_steps = 0;              ///< physics steps between a state measurement and its torque
  double null_space_stiffness_nm_per_rad = 5;
  double null_space_damping_nm_s_per_rad = 0.5;
  double singularity_damping_m = 0.02;  ///< λ of the damped least-squares pseudo-inverse
  /// true: operational-space impedance, the tool behaves like the free flange's mass and inertia (the wrist
  /// sensor's wrench fed back; needs a prompt 1 kHz loop); false: Jacobian-transpose impedance, the arm's own
  /// Cartesian inertia at the tool.
  bool inertia_shaping = false;
  /// Operational-space law only: a control period whose task torque must be scaled below this fraction to fit
  /// the joints' effort limits uses the Jacobian-transpose law instead (0: never). Near a wrist singularity the
  /// rotation rows of Λ grow without bound and the scaled torque would leave the arm coasting.
  double transpose_below_torque_scale = 0;
  std::string material;               ///< of the link colliders; empty: the tool's
  /// The URDF's chain, read once when the spec is parsed and shared by every World built from it (a run
  /// builds one per trial). Not a file key; null in a spec made in code: the World then reads `urdf`.
  std::shared_ptr<const detail::UrdfChain> chain;
};

struct WorldSpec {
  std::string source;  ///< file the spec came from (for messages)
  std::string name;
  double dt_s = 0.001;
  Eigen::Vector3d gravity_m_per_s2{0, 0, -9.81};
  SolverSpec solver;
  ContactSpec contact;
  std::map<std::string, MaterialSpec> materials;
  TableSpec table;
  std::optional<RingSpec> ring;
  std::optional<PartsSpec> parts;
  std::optional<CameraSpec> camera;  ///< an overhead depth camera (absent: none)
  ToolSpec tool;
  FlangeSpec flange;
  SensorSpec sensor;
  ImpedanceSpec impedance;
  SafetySpec safety;
  ProbeSpec probe;
  std::optional<RobotSpec> robot;
};

/// Reads and validates a world file; `overrides` are --set assignments relative to the world's root
/// ("contact.model=hunt_crossley"). Throws common::InputError naming the file and key.
WorldSpec loadWorldSpec(const std::string& path, const std::vector<std::string>& overrides = {});
/// The same from an already parsed document; `source` names it in errors.
WorldSpec parseWorldSpec(const common::Json& document, const std::string& source);
/// A robot description file (kind "robot"), read as a world's "robot": "FILE" reads it.
RobotSpec readRobotFile(const std::string& path);

/// The ring's pose as the robot's cell layout states it (no jitter): the top face centre of the
/// hole, z up. The true pose (sim::GroundTruth::pose("ring")) differs by the seeded jitter.
Eigen::Isometry3d nominalRingPose(const WorldSpec& spec);

const char* toString(ContactModel model);

}  // namespace sim
