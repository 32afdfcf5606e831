// Part detection from depth images: the table-plane fit, blobs and their centroids on exact synthetic
// images, merged parts split, the robot's own pad masked, scoring against the truth, and the whole chain
// (camera + detection) on the committed tabletop world.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "sim/world.hpp"
#include "tasks/wiping/detection_score.hpp"
#include "tasks/wiping/part_perception.hpp"
#include "tasks/wiping/part_detection.hpp"
#include "wiping_fixture.hpp"

namespace {

using namespace tasks::wiping;

/// An exact depth image of the plane z = slope·x seen from `height` above (0.5, 0, 0), with raised
/// axis-aligned square tops (centre x, y, side, height above the plane), looking straight down.
sim::DepthImage syntheticImage(double slope, const std::vector<Eigen::Vector4d>& tops, double height = 0.6) {
  sim::CameraSpec camera;
  camera.width_px = 160;
  camera.height_px = 120;
  camera.horizontal_fov_rad = 0.6;
  camera.position_m = {0.5, 0.0, height};
  camera.look_at_m = {0.5, 0.0, 0.0};
  sim::DepthImage image;
  image.frame = 0;
  image.intrinsics = sim::intrinsicsOf(camera);
  image.camera_pose = sim::cameraPoseOf(camera);
  image.depth_m.assign(160 * 120, 0.0f);
  const Eigen::Vector3d o = image.camera_pose.translation();
  for (int v = 0; v < 120; ++v)
    for (int u = 0; u < 160; ++u) {
      const Eigen::Vector3d d = image.camera_pose.linear() * image.intrinsics.ray(u, v);
      // The plane z = slope x: o.z + t d.z = slope (o.x + t d.x).
      double t = (slope * o.x() - o.z()) / (d.z() - slope * d.x());
      for (const auto& top : tops) {
        const double z_top = slope * top.x() + top.w();  // a flat top at the plane's height at its centre
        const double t_top = (z_top - o.z()) / d.z();
        const Eigen::Vector3d p = o + t_top * d;
        if (std::abs(p.x() - top.x()) <= 0.5 * top.z() && std::abs(p.y() - top.y()) <= 0.5 * top.z()) t = std::min(t, t_top);
      }
      image.depth_m[static_cast<std::size_t>(v) * 160 + u] = static_cast<float>(t);
    }
  return image;
}

}  // namespace

TEST_CASE("detection fits a tilted table plane exactly", "[wiping][detection]") {
  const double slope = 0.05;
  PartDetector detector(DetectionSpec{});
  const DetectionFrame& frame = detector.detect(syntheticImage(slope, {}), {});
  const Eigen::Vector3d normal = Eigen::Vector3d(-slope, 0, 1).normalized();
  CHECK((frame.plane.normal - normal).norm() < 1e-5);
  CHECK(frame.plane.rms_m < 1e-6);
  CHECK(frame.plane.inliers > 160 * 120 / 2);
  CHECK(frame.parts.empty());
}

TEST_CASE("detection finds each raised part with its centroid, height and area", "[wiping][detection]") {
  const std::vector<Eigen::Vector4d> tops = {{0.45, -0.05, 0.015, 0.015}, {0.55, 0.04, 0.015, 0.015},
                                             {0.52, -0.06, 0.015, 0.01}};
  PartDetector detector(DetectionSpec{});
  const DetectionFrame& frame = detector.detect(syntheticImage(0.02, tops), {});
  REQUIRE(frame.parts.size() == tops.size());
  for (const auto& top : tops) {
    const auto it = std::min_element(frame.parts.begin(), frame.parts.end(), [&](const DetectedPart& a, const DetectedPart& b) {
      return (a.position_m.head<2>() - top.head<2>()).norm() < (b.position_m.head<2>() - top.head<2>()).norm();
    });
    INFO("part at " << top.transpose());
    CHECK((it->position_m.head<2>() - top.head<2>()).norm() < 1e-3);  // a pixel is 2.6 mm here
    CHECK(it->height_m == Approx(top.w() * Eigen::Vector3d(-0.02, 0, 1).normalized().z()).margin(2e-4));
    CHECK(it->area_m2 == Approx(top.z() * top.z()).epsilon(0.25));
  }
}

TEST_CASE("detection splits parts pushed together into one blob", "[wiping][detection]") {
  // Two 15 mm cubes side by side (a 30 x 15 mm top) and three in an L.
  const std::vector<Eigen::Vector4d> tops = {{0.45, 0.0, 0.015, 0.015}, {0.465, 0.0, 0.015, 0.015},
                                             {0.55, 0.05, 0.015, 0.015}, {0.565, 0.05, 0.015, 0.015},
                                             {0.55, 0.065, 0.015, 0.015}};
  PartDetector detector(DetectionSpec{});
  const DetectionFrame& frame = detector.detect(syntheticImage(0.0, tops), {});
  REQUIRE(frame.parts.size() == tops.size());
  for (const auto& top : tops) {
    double nearest = 1;
    for (const auto& p : frame.parts) nearest = std::min(nearest, (p.position_m.head<2>() - top.head<2>()).norm());
    CHECK(nearest < 3e-3);
  }
}

TEST_CASE("detection ignores the robot's own pad and flange", "[wiping][detection]") {
  // A 120 x 40 x 10 mm pad lying on the table beside a part: without the mask it is a blob.
  const std::vector<Eigen::Vector4d> tops = {{0.5, 0.0, 0.04, 0.01}, {0.42, 0.0, 0.015, 0.015}};
  const sim::DepthImage image = syntheticImage(0.0, tops);
  RobotBox pad;
  pad.pose.translation() = Eigen::Vector3d(0.5, 0.0, 0.005);
  pad.size_m = {0.04, 0.04, 0.01};
  PartDetector detector(DetectionSpec{});
  CHECK(detector.detect(image, {}).parts.size() >= 2);
  const DetectionFrame& masked = detector.detect(image, {pad});
  REQUIRE(masked.parts.size() == 1);
  CHECK((masked.parts[0].position_m.head<2>() - Eigen::Vector2d(0.42, 0.0)).norm() < 1e-3);
}

TEST_CASE("scoring counts matches, misses and false blobs", "[wiping][detection]") {
  const sim::DepthImage image = syntheticImage(0.0, {{0.45, 0.0, 0.015, 0.015}, {0.55, 0.0, 0.015, 0.015}});
  DetectionFrame frame;
  frame.parts.resize(2);
  frame.parts[0].position_m = {0.452, 0.001, 0.0075};  // 2.2 mm off the first part
  frame.parts[1].position_m = {0.50, 0.05, 0.0075};    // nothing there
  SceneGeometry scene;
  scene.part_size_m = 0.015;
  const std::vector<Eigen::Vector3d> truth = {{0.45, 0.0, 0.0075}, {0.55, 0.0, 0.0075}, {0.5, 0.0, -0.3}};
  const FrameScore s = scoreDetections(frame, truth, image, scene, 0.015);
  CHECK(s.visible == 2);  // the third part fell off the table
  CHECK(s.matched == 1);
  CHECK(s.missed == 1);
  CHECK(s.false_blobs == 1);
  REQUIRE(s.matches.size() == 2);
  CHECK(s.matches[0].part == 0);
  CHECK(s.matches[0].error_m == Approx(std::hypot(0.002, 0.001)));
  CHECK(s.matches[1].part == -1);
}

TEST_CASE("camera and detection find the 24 scattered parts of the tabletop world", "[wiping][detection]") {
  const sim::WorldSpec spec = sim::loadWorldSpec(wiping_test::sourcePath("worlds/tabletop.json"));
  REQUIRE(spec.camera);
  SceneGeometry scene;
  scene.part_size_m = spec.parts->size_m.x();
  scene.table_min_m = spec.table.center_m - 0.5 * spec.table.size_m.head<2>();
  scene.table_max_m = spec.table.center_m + 0.5 * spec.table.size_m.head<2>();
  DetectionSpec detection;
  detection.part_size_m = scene.part_size_m;
  for (std::uint64_t seed : {1, 2, 3}) {
    sim::World world(spec, seed);
    PartDetector detector(detection);
    const DetectionFrame& frame = detector.detect(*world.depthImage(), robotBoxes(spec, world.flangePose()));
    const auto truth = world.groundTruth().positions("part");
    const FrameScore s = scoreDetections(frame, truth, *world.depthImage(), scene, 0.015);
    INFO("seed " << seed << ": " << frame.parts.size() << " blobs, " << s.matched << "/" << s.visible << " matched");
    CHECK(s.visible == 24);
    CHECK(s.matched >= 23);
    CHECK(s.false_blobs == 0);
    for (const auto& m : s.matches)
      if (m.part >= 0) CHECK(m.error_m < 0.005);
  }
}

TEST_CASE("detection tells bare table from a spot a part or an occluder covers", "[wiping][detection]") {
  // A part at (0.45, 0) and, at (0.55, 0), a 5 cm square 10 cm above the table (an arm link, say).
  PartDetector detector(DetectionSpec{});
  detector.detect(syntheticImage(0.0, {{0.45, 0.0, 0.015, 0.015}, {0.55, 0.0, 0.05, 0.10}}), {});
  CHECK(detector.showsTableAt({0.50, 0.05, 0.0075}));
  CHECK_FALSE(detector.showsTableAt({0.45, 0.0, 0.0075}));
  CHECK_FALSE(detector.showsTableAt({0.55, 0.0, 0.0075}));
  CHECK_FALSE(detector.showsTableAt({2.0, 0.0, 0.0075}));  // out of view
}

TEST_CASE("perception keeps a part the hovering pad hides, and does not double it once it is seen again", "[wiping][detection]") {
  const sim::WorldSpec spec = sim::loadWorldSpec(wiping_test::sourcePath("worlds/tabletop.json"));
  SceneGeometry scene;
  scene.part_size_m = spec.parts->size_m.x();
  PerceptionSpec remembering;
  remembering.detection.part_size_m = scene.part_size_m;
  PerceptionSpec forgetting = remembering;
  forgetting.remember_hidden_parts = false;
  sim::World world(spec, 1);
  PartPerception with(remembering, spec, scene), without(forgetting, spec, scene);
  REQUIRE(with.update(world));
  REQUIRE(without.update(world));
  REQUIRE(with.parts_m().size() == 24);
  const Eigen::Vector3d hidden = world.groundTruth().positions("part")[0];
  const auto near = [&](const std::vector<Eigen::Vector3d>& parts) {
    return std::any_of(parts.begin(), parts.end(), [&](const Eigen::Vector3d& p) { return (p - hidden).head<2>().norm() < 0.005; });
  };
  // The pad 3 cm above that part: the camera no longer sees it.
  const Eigen::Isometry3d start = world.flangePose();
  Eigen::Isometry3d hover = start;
  hover.translation() = hidden + Eigen::Vector3d(0, 0, 0.5 * scene.part_size_m + 0.03 + spec.tool.size_m.z());
  world.resetFlange(hover);
  REQUIRE(with.update(world));
  REQUIRE(without.update(world));
  CHECK_FALSE(near(without.parts_m()));
  CHECK(near(with.parts_m()));
  CHECK(with.parts_m().size() == 24);
  CHECK(with.stats().remembered >= 1);
  // Move the pad away: the part is seen again, once.
  world.resetFlange(start);
  REQUIRE(with.update(world));
  CHECK(with.parts_m().size() == 24);
  CHECK(near(with.parts_m()));
}
