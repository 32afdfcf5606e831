// `harness probe`: one descent, one JSON line; bad input exits 2 with one line.
#include <catch2/catch.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "common/json_file.hpp"

namespace {

struct Run {
  int exit_code;
  std::string out;
};

Run harness(const std::string& args) {
  const std::string command = std::string(SKILL_HARNESS_EXE) + " " + args + " 2>&1";
  Run run{0, ""};
  FILE* pipe = popen(command.c_str(), "r");
  REQUIRE(pipe != nullptr);
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe)) run.out += buffer;
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

const std::string kWorld = std::string(SKILL_SOURCE_DIR) + "/worlds/peg_ring.json";

}  // namespace

TEST_CASE("probe prints one JSON line with the ground truth and the wrench", "[harness][probe]") {
  const auto inside = harness("probe " + kWorld + " --offset 0.0005,0");
  REQUIRE(inside.exit_code == 0);
  const auto j = common::parseJsonText(inside.out, "probe output");
  CHECK(j.at("inserted").get<bool>());
  for (const char* key : {"wrench", "peak_wrench"}) CHECK(j.at(key).size() == 6);
  for (const char* key : {"contact_time_s", "steps", "steps_per_second"}) CHECK(j.at(key).is_number());
  CHECK(inside.out.find('\n') == inside.out.size() - 1);

  const auto on_top = harness("probe " + kWorld + " --offset 0,-0.003");
  REQUIRE(on_top.exit_code == 0);
  const auto k = common::parseJsonText(on_top.out, "probe output");
  CHECK_FALSE(k.at("inserted").get<bool>());
  CHECK(k.at("wrench")[2].get<double>() > 5.0);  // the ring pushes back up
  CHECK(k.at("contact_time_s").get<double>() > 0);
}

TEST_CASE("probe applies --set to the world", "[harness][probe]") {
  const auto run = harness("probe " + kWorld + " --offset 0.0005,0 --set contact.model=hunt_crossley");
  REQUIRE(run.exit_code == 0);
  CHECK(common::parseJsonText(run.out, "probe output").at("contact_model") == "hunt_crossley");
}

TEST_CASE("probe rejects bad input with exit code 2 and one line", "[harness][probe]") {
  const std::vector<std::string> cases = {"probe " + kWorld + " --offset 1",
                                          "probe " + kWorld + " --offset 0,0 --set ring.pieces=3",
                                          "probe " + kWorld + " --offset 0,0 --set contact.modle=rigid",
                                          "probe /no/such/world.json --offset 0,0",
                                          "probe " + std::string(SKILL_SOURCE_DIR) + "/worlds/tabletop.json --offset 0,0"};
  for (const std::string& args : cases) {
    const auto run = harness(args);
    INFO(args << " -> " << run.out);
    CHECK(run.exit_code == 2);
    CHECK(run.out.find('\n') == run.out.size() - 1);
  }
}
