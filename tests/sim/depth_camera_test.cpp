// The simulated depth camera: geometry of its images, noise and dropout statistics, occlusion by the
// robot, its rate, determinism, and the batched ray cast against Bullet's own per-ray test.
#include <catch2/catch.hpp>

#include <cmath>

#include "common/input_error.hpp"
#include "sim_test_support.hpp"

namespace {

constexpr double kHeight = 0.6;  // camera above the table top (z = 0)

/// The tabletop world with an overhead camera `kHeight` above (0.5, 0.2), looking straight down, and the
/// flange parked outside its view unless a test moves it.
common::Json cameraWorld() {
  common::Json doc = sim_test::worldJson("tabletop.json");
  doc["camera"] = {{"width_px", 120},          {"height_px", 90},          {"horizontal_fov_rad", 0.6},
                   {"position_m", {0.5, 0.2, kHeight}}, {"look_at_m", {0.5, 0.2, 0.0}}, {"up_hint", {1, 0, 0}},
                   {"rate_hz", 10},            {"min_range_m", 0.1},       {"max_range_m", 2.0},
                   {"depth_noise_std_at_1m_m", 0.0}, {"dropout_probability", 0.0}};
  doc["flange"]["start_position_m"] = {0.5, -0.4, 0.05};
  doc["parts"]["count"] = 0;
  return doc;
}

sim::WorldSpec spec(common::Json doc, const std::vector<std::string>& overrides = {}) {
  for (const auto& o : overrides) common::applyOverride(doc, o);
  return sim::parseWorldSpec(doc, "cameraWorld");
}

}  // namespace

TEST_CASE("the camera's frame has x right, y down in the image and z along its axis", "[sim][camera]") {
  const auto s = spec(cameraWorld());
  const Eigen::Isometry3d pose = sim::cameraPoseOf(*s.camera);
  CHECK((pose.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d(0, 0, -1)).norm() < 1e-12);
  CHECK((pose.linear() * -Eigen::Vector3d::UnitY() - Eigen::Vector3d(1, 0, 0)).norm() < 1e-12);  // image up = +x
  CHECK(pose.linear().determinant() == Approx(1.0));
  const sim::PinholeIntrinsics k = sim::intrinsicsOf(*s.camera);
  const Eigen::Vector3d r = k.ray(7, 11);
  const Eigen::Vector2d uv = k.project(2.5 * r);
  CHECK(uv.x() == Approx(7.5));
  CHECK(uv.y() == Approx(11.5));
}

TEST_CASE("a plane at a known distance reads that distance within the configured noise", "[sim][camera]") {
  const double sigma1 = 0.004;
  const auto s = spec(cameraWorld(), {"camera.depth_noise_std_at_1m_m=" + std::to_string(sigma1)});
  sim::World world(s, 3);
  const sim::DepthImage& image = *world.depthImage();
  REQUIRE(image.frame == 0);
  double sum = 0, sum_sq = 0;
  int n = 0;
  for (float z : image.depth_m) {
    REQUIRE(z > 0);  // the table fills the view; no dropout configured
    sum += z - kHeight;
    sum_sq += (z - kHeight) * (z - kHeight);
    ++n;
  }
  const double sigma = sigma1 * kHeight * kHeight;  // 1.44 mm at 0.6 m
  const double mean = sum / n, std_dev = std::sqrt(sum_sq / n - mean * mean);
  CHECK(std::abs(mean) < 4 * sigma / std::sqrt(n));
  CHECK(std_dev == Approx(sigma).epsilon(0.03));
  // Without noise the depth is exact, and every pixel sees the table top through its own ray.
  sim::World exact(spec(cameraWorld()), 3);
  for (int v = 0; v < 90; v += 7)
    for (int u = 0; u < 120; u += 5) {
      CHECK(exact.depthImage()->at(u, v) == Approx(kHeight).margin(1e-6));
      CHECK(std::abs(exact.depthImage()->pointAt(u, v).z()) < 1e-6);
    }
}

TEST_CASE("the noise grows with the square of the range", "[sim][camera]") {
  auto stdAt = [](double height_m) {
    auto doc = cameraWorld();
    doc["camera"]["position_m"] = {0.5, 0.2, height_m};
    doc["camera"]["depth_noise_std_at_1m_m"] = 0.004;
    sim::World world(spec(doc), 9);
    double sq = 0;
    for (float z : world.depthImage()->depth_m) sq += (z - height_m) * (z - height_m);
    return std::sqrt(sq / static_cast<double>(world.depthImage()->depth_m.size()));
  };
  CHECK(stdAt(0.9) / stdAt(0.45) == Approx(4.0).epsilon(0.05));
}

TEST_CASE("dropout and range limits give no return", "[sim][camera]") {
  sim::World dropped(spec(cameraWorld(), {"camera.dropout_probability=0.2"}), 4);
  const auto& d = dropped.depthImage()->depth_m;
  const double zeros = static_cast<double>(std::count(d.begin(), d.end(), 0.0f));
  const double n = static_cast<double>(d.size()), p = 0.2;
  CHECK(std::abs(zeros / n - p) < 4 * std::sqrt(p * (1 - p) / n));
  sim::World too_far(spec(cameraWorld(), {"camera.max_range_m=0.5"}), 4);
  for (float z : too_far.depthImage()->depth_m) REQUIRE(z == 0.0f);
  sim::World too_near(spec(cameraWorld(), {"camera.min_range_m=0.7"}), 4);
  for (float z : too_near.depthImage()->depth_m) REQUIRE(z == 0.0f);
}

TEST_CASE("a box of known size shows the right pixel footprint", "[sim][camera]") {
  auto doc = cameraWorld();
  const double side = 0.04, top = side;
  doc["parts"] = {{"count", 1}, {"size_m", {side, side, side}}, {"mass_kg", 0.05}, {"material", "plastic"},
                  {"region_min_m", {0.5199, 0.1799}}, {"region_max_m", {0.5201, 0.1801}}};
  sim::World world(spec(doc), 2);
  const sim::DepthImage& image = *world.depthImage();
  const Eigen::Vector3d truth = world.groundTruth().positions("part").at(0);
  int on_top = 0, on_side = 0;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (int v = 0; v < image.intrinsics.height_px; ++v)
    for (int u = 0; u < image.intrinsics.width_px; ++u) {
      const double z = image.at(u, v);
      if (std::abs(z - (kHeight - top)) < 1e-6) {
        ++on_top;
        centroid += image.pointAt(u, v);
      } else if (z > kHeight - top && z < kHeight - 1e-6) {
        ++on_side;  // the box is 28 mm off the optical axis: its two far faces show a sliver < 1 px wide
      } else {
        REQUIRE(z == Approx(kHeight).margin(1e-6));
      }
    }
  // A pixel at depth z covers (z / f)² of a plane facing the camera; the boundary pixels are in or out.
  const double pixel_m = (kHeight - top) / image.intrinsics.focal_px;
  const double expected = side * side / (pixel_m * pixel_m);
  const double perimeter_px = 4 * side / pixel_m;
  INFO("pixel " << pixel_m * 1e3 << " mm, expected " << expected << " px, found " << on_top);
  CHECK(std::abs(on_top - expected) < 0.5 * perimeter_px);
  CHECK(on_side <= 0.5 * perimeter_px);  // at most one pixel along each of the two far faces
  centroid /= on_top;
  CHECK((centroid.head<2>() - truth.head<2>()).norm() < 0.5 * pixel_m);
}

TEST_CASE("the wiper and flange occlude the parts beneath them", "[sim][camera]") {
  auto doc = cameraWorld();
  doc["parts"] = {{"count", 1}, {"size_m", {0.015, 0.015, 0.015}}, {"mass_kg", 0.01}, {"material", "plastic"},
                  {"region_min_m", {0.4999, 0.1999}}, {"region_max_m", {0.5001, 0.2001}}};
  auto part_top_pixels = [](const sim::World& w) {
    int n = 0;
    for (float z : w.depthImage()->depth_m) n += std::abs(z - (kHeight - 0.015)) < 1e-4 ? 1 : 0;
    return n;
  };
  sim::World open(spec(doc), 1);
  CHECK(part_top_pixels(open) > 20);
  // A reset teleports the flange over the part: the camera's latest frame shows it there.
  sim::World reset(spec(doc), 1);
  Eigen::Isometry3d over = Eigen::Isometry3d::Identity();
  over.translation() << 0.5, 0.2, 0.08;
  reset.resetFlange(over);
  CHECK(reset.depthImage()->frame == 1);
  CHECK(reset.depthImage()->stamp_s == 0.0);
  CHECK(part_top_pixels(reset) == 0);
  doc["flange"]["start_position_m"] = {0.5, 0.2, 0.08};  // pad 5.5 cm above the part
  sim::World covered(spec(doc), 1);
  CHECK(part_top_pixels(covered) == 0);
  const auto& d = covered.depthImage()->depth_m;
  CHECK(*std::min_element(d.begin(), d.end()) == Approx(kHeight - 0.08 - 0.02).margin(1e-6));  // flange top
}

TEST_CASE("frames come at the camera's rate of simulated time", "[sim][camera]") {
  sim::World world(spec(cameraWorld(), {"camera.rate_hz=10"}), 1);
  sim_test::run(world, 0.25);
  CHECK(world.depthImage()->frame == 2);
  CHECK(world.depthImage()->stamp_s == Approx(0.2));
  sim_test::run(world, 0.75);
  CHECK(world.depthImage()->frame == 10);
  CHECK(world.depthImage()->stamp_s == Approx(1.0));
}

TEST_CASE("camera noise is seeded: same seed same image, another seed another", "[sim][camera]") {
  const auto s = spec(cameraWorld(), {"camera.depth_noise_std_at_1m_m=0.003", "camera.dropout_probability=0.05"});
  sim::World a(s, 5), b(s, 5), c(s, 6);
  CHECK(a.depthImage()->depth_m == b.depthImage()->depth_m);
  CHECK(a.depthImage()->depth_m != c.depthImage()->depth_m);
  // The camera's stream is its own: the scene does not move with it.
  auto with_parts = cameraWorld();
  with_parts["parts"]["count"] = 5;
  auto without = with_parts;
  without.erase("camera");
  CHECK(sim::World(spec(with_parts), 8).groundTruth().positions("part") ==
        sim::World(spec(without), 8).groundTruth().positions("part"));
}

TEST_CASE("the batched ray cast matches Bullet's per-ray test within its tolerance", "[sim][camera]") {
  auto doc = sim_test::worldJson("tabletop.json");
  doc["camera"] = {{"width_px", 80}, {"height_px", 60}, {"position_m", {0.55, 0.05, 0.7}},
                   {"look_at_m", {0.5, -0.05, 0.0}}, {"depth_noise_std_at_1m_m", 0.0}, {"dropout_probability", 0.0}};
  doc["flange"]["start_position_m"] = {0.45, 0.0, 0.06};
  auto per_ray = doc;
  per_ray["camera"]["batched_ray_cast"] = false;
  sim::World fast(spec(doc), 7), reference(spec(per_ray), 7);
  const auto& a = fast.depthImage()->depth_m;
  const auto& b = reference.depthImage()->depth_m;
  REQUIRE(a.size() == b.size());
  // Same returns everywhere; the depths agree except where Bullet's iterative ray-versus-convex cast reads
  // short on the side of a part (up to 2.4 mm on 6 of 4800 pixels here); the slab test is exact.
  int differ = 0, parts_seen = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    REQUIRE((a[i] > 0) == (b[i] > 0));
    parts_seen += a[i] > 0 && a[i] < 0.69f ? 1 : 0;
    CHECK(std::abs(a[i] - b[i]) < 3e-3f);
    if (std::abs(a[i] - b[i]) > 1e-4f) {
      ++differ;
      CHECK(b[i] < a[i]);
    }
  }
  CHECK(parts_seen > 100);
  CHECK(differ <= static_cast<int>(a.size() / 400));
}

TEST_CASE("bad camera sections are one-line errors naming the key", "[sim][camera]") {
  auto bad = [](const std::string& override_text) {
    try {
      spec(cameraWorld(), {override_text});
    } catch (const common::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(bad("camera.width_px=0"), Catch::Contains("camera.width_px"));
  CHECK_THAT(bad("camera.lens=1"), Catch::Contains("camera.lens"));
  CHECK_THAT(bad("camera.up_hint=[0,0,1]"), Catch::Contains("camera.up_hint"));
  CHECK_THAT(bad("camera.max_range_m=0.05"), Catch::Contains("camera.max_range_m"));
  CHECK_THAT(bad("camera.dropout_probability=1.5"), Catch::Contains("camera.dropout_probability"));
  CHECK_THAT(bad("camera.position_m=\"up\""), Catch::Contains("camera.position_m"));
}
