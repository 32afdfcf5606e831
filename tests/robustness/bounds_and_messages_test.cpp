// No runaway (bounded expansion, steps and basis), messages that name the flag or file at fault, and exit
// statuses that tell a failed batch from a successful one.
#include <regex>

#include "workspace.hpp"

using Catch::Matchers::Contains;
using robustness::sh;
using robustness::shipped;
using robustness::kDemo;
using robustness::kSkill;
using robustness::Workspace;

namespace {


std::string nestedSubTrees(int levels, int uses) {
  std::string xml = "<root BTCPP_format=\"4\" main_tree_to_execute=\"T0\">\n";
  for (int i = 0; i < levels; ++i) {
    xml += "<BehaviorTree ID=\"T" + std::to_string(i) + "\"><Sequence>";
    for (int u = 0; u < uses; ++u) xml += "<SubTree ID=\"T" + std::to_string(i + 1) + "\"/>";
    xml += "</Sequence></BehaviorTree>\n";
  }
  return xml + "<BehaviorTree ID=\"T" + std::to_string(levels) + "\"><AlwaysSuccess/></BehaviorTree>\n</root>\n";
}

std::string nestedInverters(int depth) {
  std::string xml = "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Deep\">";
  for (int i = 0; i < depth; ++i) xml += "<Inverter>";
  xml += "<AlwaysSuccess/>";
  for (int i = 0; i < depth; ++i) xml += "</Inverter>";
  return xml + "</BehaviorTree></root>\n";
}

}  // namespace

TEST_CASE("a tree that expands beyond the node bound is refused at once") {
  Workspace ws;
  ws.write("bomb.xml", nestedSubTrees(30, 2));  // 2^30 leaves from 2 kB
  ws.expectRefused("validate bomb.xml", "the tree expands to more than 100000 nodes");
  ws.write("wide.xml", nestedSubTrees(10, 2));  // 2^10: a big but real tree is fine
  CHECK(ws.harness("validate wide.xml").exit_code == 0);
}

TEST_CASE("the XML depth limit is named as such; trees deep enough for real use pass") {
  Workspace ws;
  ws.write("deep.xml", nestedInverters(150));
  ws.expectRefused("validate deep.xml", "elements nest more than 100 deep, the XML parser's limit");
  ws.write("fine.xml", nestedInverters(90));
  const auto r = ws.harness("validate fine.xml");
  INFO(r.output);
  CHECK(r.exit_code == 0);
}

TEST_CASE("rollouts are bounded in steps and must be finite") {
  Workspace ws;
  ws.expectRefused("rollout " + kSkill + " --out t.csv --tau 1e9", "--tau': the rollout (tau = 1e+09 s, steps of 0.001 s) would take 1e+12 steps");
  ws.expectRefused("rollout " + kSkill + " --out t.csv --dt 1e-12", "--dt': the rollout (tau = ");
  ws.expectRefused("rollout " + kSkill + " --out t.csv --tau 1e9", "above the limit of 1000000 steps");
  common::Json skill = common::readJsonFile(shipped("experiments/skills/insert.json"));
  for (auto& row : skill["weights"])
    for (auto& w : row) w = 1.7e308;  // overlapping bases sum past the largest double
  ws.write("huge.json", skill.dump());
  ws.expectRefused("rollout huge.json --out t.csv", "huge.json: the rollout is not finite");
}

TEST_CASE("fit bounds the basis by the demo's samples") {
  Workspace ws;
  ws.expectRefused("fit " + kDemo + " --out s.json --basis 1000000", "--basis': 1000000 basis functions for a demo of");
  ws.expectRefused("fit " + kDemo + " --out s.json --basis 1", "--basis'");
}

TEST_CASE("a demo whose last time lost its decimal point is refused, naming the demo") {
  Workspace ws;
  // 0.114707 typed as 114707: still increasing, so only the span gives it away (a 5.7e7-step fit report).
  std::string csv = test_support::readAll(shipped("experiments/demos/insert_1.csv"));
  const auto last = csv.rfind('\n', csv.size() - 2) + 1;
  csv = csv.substr(0, last) + "114707" + csv.substr(csv.find(',', last));
  ws.write("typo.csv", csv);
  ws.expectRefused("fit typo.csv --out s.json --method lwr", "typo.csv: key 't': the rollout to ");
  ws.expectRefused("fit typo.csv --out s.json --method lwr", "above the limit of 1000000 steps");
}

TEST_CASE("flag errors name flags that exist") {
  Workspace ws;
  ws.jsonCopy("experiments/peg_ring.json", "exp.json");
  for (const char* jobs : {"0", "-1", "abc", "99999999999999999999"})
    ws.expectRefused(std::string("run exp.json --out o --jobs ") + jobs, "--jobs: expected a whole number from 1 to 1024");
  ws.expectRefused("fit " + kDemo + " --out s.json --smoothing -1", "key '--smoothing': must be >= 0");
  // A problem of the skill file is the file's, not a flag's.
  ws.write("still.json", std::regex_replace(test_support::readAll(shipped("experiments/skills/insert.json")),
                                            std::regex("\"alpha\": *[0-9.e+-]+"), "\"alpha\": 0"));
  const auto r = ws.harness("rollout still.json --out t.csv");
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.output, Contains("still.json"));
  CHECK(r.output.find("--skill") == std::string::npos);
}

TEST_CASE("failed runs are not a success: exit 3 if some failed, 4 if all did; resource failures are redone") {
  Workspace ws;
  ws.jsonCopy("experiments/peg_ring.json", "exp.json");
  const std::string tiny = " --jobs 1 --seeds 1..2 --set trials.insertions=1 --set 'table.checkpoints=[0]' --set table.window=1 --quiet";
  REQUIRE(ws.harness("run exp.json --out o" + tiny).exit_code == 0);
  std::vector<std::string> ids;
  for (const auto& e : robustness::fs::directory_iterator(ws.file("o/runs"))) ids.push_back(e.path().stem().string());
  std::sort(ids.begin(), ids.end());
  REQUIRE(ids.size() == 2);
  // The machine refused a resource: --resume redoes the run, and it succeeds.
  ws.write("o/runs/" + ids[0] + ".failed", "fork: Resource temporarily unavailable");
  auto r = ws.harness("run exp.json --out o --resume" + tiny);
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.output, Contains("runs: 2 (1 run now, 1 kept from before, 0 failed)"));
  CHECK_FALSE(robustness::fs::exists(ws.file("o/runs/" + ids[0] + ".failed")));
  // A run's own failure is kept, and reported.
  ws.write("o/runs/" + ids[0] + ".failed", "run crashed: signal 11 (Segmentation fault)");
  r = ws.harness("run exp.json --out o --resume" + tiny);
  INFO(r.output);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.output, Contains("harness: 1 of 2 runs failed (see failed_runs in o/summary.json)"));
  ws.write("o/runs/" + ids[1] + ".failed", "run crashed: signal 6 (Aborted)");
  r = ws.harness("run exp.json --out o --resume" + tiny);
  INFO(r.output);
  CHECK(r.exit_code == 4);
  CHECK_THAT(r.output, Contains("harness: every run failed"));
}

TEST_CASE("a physics blow-up in the calibration fails the run with its error recorded") {
  Workspace ws;
  ws.jsonCopy("experiments/peg_ring.json", "exp.json");
  // The calibration descends at 5 cm/s: a speed limit of 1 mm/s stops it as a blow-up would.
  const auto r = ws.harness("run exp.json --out o --set world.safety.max_speed_m_per_s=0.001 " + std::string(robustness::kTinyRun));
  INFO(r.output);
  CHECK(r.exit_code == 4);
  const common::Json summary = common::readJsonFile(ws.file("o/summary.json"));
  REQUIRE(summary.at("failed_runs").size() == 1);
  CHECK_THAT(summary["failed_runs"][0].at("error").get<std::string>(), Contains("physics blow-up"));
}

TEST_CASE("skill values no controller could run are refused on the skill file's key") {
  Workspace ws;
  const common::Json skill = common::readJsonFile(shipped("experiments/skills/insert.json"));
  const auto variant = [&](const std::string& name, const std::string& key, const common::Json& value) {
    common::Json s = skill;
    s[key] = value;
    ws.write(name, s.dump());
  };
  variant("alpha.json", "alpha", 1e300);
  ws.expectRefused("rollout alpha.json --out t.csv", "alpha.json: key 'alpha': alpha = 1e+300 is above 700");
  variant("k.json", "k", 1e300);
  ws.expectRefused("rollout k.json --out t.csv", "k.json: key 'k': k = 1e+300");
  ws.expectRefused("rollout k.json --out t.csv", "no controller runs faster than 1e-06 s");
  // The skill's own duration is the file's fault, not --dt's.
  variant("tau.json", "tau_s", 1e9);
  ws.expectRefused("rollout tau.json --out t.csv", "tau.json: key 'tau_s': the rollout (tau = 1e+09 s");
  // A limit is printed as a number, not as 0.000000.
  ws.expectRefused("rollout " + kSkill + " --out t.csv --dt 0.5", "0.5 s exceeds the rk4 stability limit 0.348");
  variant("newline.json", "columns", common::Json::array({"x\ny", "y", "z"}));
  ws.expectRefused("rollout newline.json --out t.csv", "key 'columns[0]': a column name may not hold");
  variant("twice.json", "columns", common::Json::array({"x", "y", "x"}));
  ws.expectRefused("rollout twice.json --out t.csv", "key 'columns[2]': column name 'x' given twice");
  ws.expectRefused("validate twice.json", "column name 'x' given twice");
}

TEST_CASE("a smoothing window longer than the demo is refused, not clamped") {
  Workspace ws;
  ws.expectRefused("fit " + kDemo + " --out s.json --smoothing 1e9", "key '--smoothing': a window of 1e+09 s is longer than the demo");
}

TEST_CASE("a BLS too large for memory is refused before a batch writes anything") {
  Workspace ws;
  ws.jsonCopy("experiments/peg_ring.json", "exp.json");
  ws.expectRefused("run exp.json --out o --set policy.bls.feature_windows=100000 --set policy.bls.nodes_per_window=100000 " +
                       std::string(robustness::kTinyRun),
                   "key 'policy.bls.nodes_per_window': feature_windows x nodes_per_window + enhancement_nodes = 1e+10 nodes");
  ws.jsonCopy("experiments/peg_ring.json", "wide.json", {"policy.bls.enhancement_nodes=30000"});
  ws.expectRefused("validate wide.json", "key 'policy.bls.enhancement_nodes'");
  ws.expectRefused("validate wide.json", "at most 20000 nodes");
}

TEST_CASE("messages are ours: no command names the commands, no library wording") {
  Workspace ws;
  ws.expectRefused("", "harness: give a command: run, fit, rollout");
}
