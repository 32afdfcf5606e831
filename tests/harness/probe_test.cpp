// `harness probe`: one descent, one JSON line; bad input exits 2 with one line.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "common/json_file.hpp"
#include "support/temp_dir.hpp"
#include "support/paths.hpp"

namespace {

struct Run {
  int exit_code;
  std::string out;
};

Run probeHarness(const std::string& args) {
  const std::string command = test_support::harnessExe() + " " + args + " 2>&1";
  Run run{0, ""};
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe)) run.out += buffer;
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

const std::string kWorld = test_support::sourceDir() + "/worlds/peg_ring.json";

}  // namespace

TEST_CASE("probe prints one JSON line with the ground truth and the wrench", "[harness][probe]") {
  const auto inside = probeHarness("probe " + kWorld + " --offset 0.0005,0");
  REQUIRE(inside.exit_code == 0);
  const auto j = common::parseJsonText(inside.out, "probe output");
  CHECK(j.at("inserted").get<bool>());
  for (const char* key : {"wrench", "peak_wrench"}) CHECK(j.at(key).size() == 6);
  for (const char* key : {"contact_time_s", "steps", "steps_per_second"}) CHECK(j.at(key).is_number());
  CHECK(inside.out.find('\n') == inside.out.size() - 1);

  const auto on_top = probeHarness("probe " + kWorld + " --offset 0,-0.003");
  REQUIRE(on_top.exit_code == 0);
  const auto k = common::parseJsonText(on_top.out, "probe output");
  CHECK_FALSE(k.at("inserted").get<bool>());
  CHECK(k.at("wrench")[2].get<double>() > 5.0);  // the ring pushes back up
  CHECK(k.at("contact_time_s").get<double>() > 0);
}

TEST_CASE("probe applies --set to the world", "[harness][probe]") {
  const auto run = probeHarness("probe " + kWorld + " --offset 0.0005,0 --set contact.model=hunt_crossley");
  REQUIRE(run.exit_code == 0);
  CHECK(common::parseJsonText(run.out, "probe output").at("contact_model") == "hunt_crossley");
}

TEST_CASE("probe rejects bad input with exit code 2 and one line", "[harness][probe]") {
  const std::vector<std::string> cases = {"probe " + kWorld + " --offset 1",
                                          "probe " + kWorld + " --offset 0,0 --set ring.pieces=3",
                                          "probe " + kWorld + " --offset 0,0 --set contact.modle=rigid",
                                          "probe /no/such/world.json --offset 0,0",
                                          "probe " + test_support::sourceDir() + "/worlds/tabletop.json --offset 0,0",
                                          "probe " + kWorld + " --offset 1e300,0",
                                          "probe " + kWorld + " --offset 0,0.5",
                                          "probe " + kWorld + " --grid 0,2,3 --out /tmp/never.csv"};
  for (const std::string& args : cases) {
    const auto run = probeHarness(args);
    INFO(args << " -> " << run.out);
    CHECK(run.exit_code == 2);
    CHECK(run.out.find('\n') == run.out.size() - 1);
  }
  // An offset off the table is named as such (the table top is 0.8 m across, the ring at its centre).
  const auto off = probeHarness("probe " + kWorld + " --offset 0,0.5");
  CHECK(off.out.find("--offset: the peg would come down off the table: the table top reaches 0.4 m in x and 0.4 m in y") !=
        std::string::npos);
  CHECK(probeHarness("probe " + kWorld + " --offset 0,0.39").exit_code != 2);
}

TEST_CASE("probe --grid writes one CSV row per probe, offsets in the annulus, same seed same file", "[harness][probe]") {
  const test_support::TempDir tmp;
  const std::string dir = tmp.path().string();
  const auto run = probeHarness("probe " + kWorld + " --grid 0.0002,0.003,6 --seed 5 --out " + dir + "/a.csv");
  REQUIRE(run.exit_code == 0);
  const auto summary = common::parseJsonText(run.out, "probe summary");
  CHECK(summary.at("probes") == 6);
  std::ifstream in(dir + "/a.csv");
  std::string header, line;
  std::getline(in, header);
  CHECK(header.rfind("probe,offset_x_m,offset_y_m,offset_m,inserted,insertion_depth_m,fx_n", 0) == 0);
  int rows = 0, inserted = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) v.push_back(std::stod(f));
    REQUIRE(v.size() == 20);
    CHECK(std::hypot(v[1], v[2]) == Approx(v[3]));
    CHECK(v[3] >= 0.0002);
    CHECK(v[3] <= 0.003);
    CHECK(v[4] == (v[3] < 0.001 ? 1 : 0));  // the clearance: in below 1 mm (none here at 0.8-1.2 mm)
    if (v[4] == 0) CHECK(v[8] > 5.0);       // landed: the ring pushes back up
    inserted += static_cast<int>(v[4]);
    ++rows;
  }
  CHECK(rows == 6);
  CHECK(summary.at("inserted") == inserted);
  REQUIRE(probeHarness("probe " + kWorld + " --grid 0.0002,0.003,6 --seed 5 --out " + dir + "/b.csv").exit_code == 0);
  auto slurp = [](const std::string& p) {
    std::ifstream f(p);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  CHECK(slurp(dir + "/a.csv") == slurp(dir + "/b.csv"));
}

TEST_CASE("probe --grid rejects bad input with exit code 2 and one line, writing nothing", "[harness][probe]") {
  const test_support::TempDir tmp;
  const std::string out = (tmp.path() / "grid.csv").string();
  for (const std::string& args :
       {"probe " + kWorld + " --grid 0.001,0.002 --out " + out, "probe " + kWorld + " --grid 0.003,0.001,4 --out " + out,
        "probe " + kWorld + " --grid 0,0.002,0 --out " + out, "probe " + kWorld + " --grid 0,nan,3 --out " + out,
        "probe " + kWorld + " --grid 0,0.002,2.5 --out " + out, "probe " + kWorld + " --grid 0,0.002,3",
        "probe " + kWorld + " --grid 0,0.002,3 --offset 0,0 --out " + out, "probe " + kWorld,
        "probe " + kWorld + " --offset 0,0 --out " + out}) {
    const auto run = probeHarness(args);
    INFO(args << " -> " << run.out);
    CHECK(run.exit_code == 2);
    CHECK(run.out.find('\n') == run.out.size() - 1);
  }
  CHECK_FALSE(std::ifstream(out).good());
}
