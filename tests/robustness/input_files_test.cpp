// Bad input files of every kind: exit 2, one line naming the file and the key or line, nothing written.
// Each case was a crash, an "internal error", a hang or a silent acceptance before (issue 20).
#include "workspace.hpp"

using robustness::sh;
using robustness::Workspace;

namespace {

const char* const kExperiment = "experiments/peg_ring.json";
const char* const kWorld = "worlds/peg_ring.json";

}  // namespace

TEST_CASE("numbers beyond a double's range are bad input with their place, in files and in --set") {
  Workspace ws;
  ws.write("huge.json", "{\"kind\": \"world\",\n \"dt_s\": 1e400}");
  ws.expectRefused("validate huge.json", "huge.json:2:");
  ws.expectRefused("validate huge.json", "out of the range of a double");
  ws.write("tiny.json", "{\"kind\": \"world\", \"dt_s\": -1e400}");
  ws.expectRefused("validate tiny.json", "out of the range of a double");
  const std::string exp = ws.jsonCopy(kExperiment, "exp.json");
  ws.expectRefused("run exp.json --out o --set trials.insertions=1e400", "out of the range of a double");
  ws.expectRefused("run exp.json --out o --set world.dt_s=-1e400", "out of the range of a double");
}

TEST_CASE("a key given twice in one object is an error naming its path") {
  Workspace ws;
  ws.write("dup.json", R"({"kind": "world", "flange": {"mass_kg": 1, "mass_kg": 2}})");
  ws.expectRefused("validate dup.json", "key 'flange.mass_kg': duplicate key");
  ws.write("dup_array.json", R"({"kind": "disturbances", "events": [{"type": "force"}, {"type": "force", "type": "drag"}]})");
  ws.expectRefused("validate dup_array.json", "key 'events[1].type': duplicate key");
  ws.jsonCopy(kExperiment, "exp.json");
  ws.expectRefused("run exp.json --out o --set 'policy.bls={\"ridge\": 1, \"ridge\": 2}'", "duplicate key");
}

TEST_CASE("bytes that are not UTF-8 are refused where they enter, before any simulation") {
  Workspace ws;
  ws.jsonCopy(kExperiment, "exp.json");
  ws.expectRefused("run exp.json --out o --set 'policy.type=\xff\xfe'", "not valid UTF-8");
  ws.write("bad_header.csv", "t,x,\xff\n0,0,0\n0.1,1,1\n0.2,2,2\n");
  ws.expectRefused("fit bad_header.csv --out s.json --method lwr", "bad_header.csv:1: the header is not valid UTF-8");
  std::string tree = test_support::readAll(robustness::shipped("experiments/trees/peg_ring.xml"));
  const auto at = tree.find("name=\"");
  REQUIRE(at != std::string::npos);
  tree.insert(at + 6, "\xc3\x28");  // a lead byte without its continuation
  ws.write("bad_name.xml", tree);
  ws.expectRefused("validate bad_name.xml", "not valid UTF-8");
  // In a run every tree is built before anything is written: no folder is left behind.
  ws.jsonCopy(kExperiment, "exp_bad_tree.json", {"tree=" + ws.file("bad_name.xml")});
  ws.expectRefused("run exp_bad_tree.json --out o " + std::string(robustness::kTinyRun), "bad_name.xml:");
  ws.expectRefused("run exp_bad_tree.json --out o " + std::string(robustness::kTinyRun), "not valid UTF-8");
}

TEST_CASE("a peg-ring experiment pointed at a world that cannot serve it is rejected before it runs") {
  Workspace ws;
  ws.jsonCopy(kExperiment, "exp.json", {"world=" + robustness::shipped("worlds/tabletop.json")});
  ws.expectRefused("run exp.json --out o", "the peg_ring task needs a ring");
  ws.expectRefused("validate exp.json", "the peg_ring task needs a ring");
}

TEST_CASE("an experiment's tree may use only its own task's nodes, in validate and in run") {
  Workspace ws;
  // The wiping tree builds against the wiping nodes, but a peg-ring run registers only its own.
  const std::string wiping_tree = robustness::shipped("experiments/trees/wiping.xml");
  ws.jsonCopy(kExperiment, "exp.json", {"tree=" + wiping_tree});
  ws.expectRefused("validate exp.json", "wiping.xml:");
  ws.expectRefused("validate exp.json", "TableClean");
  ws.expectRefused("run exp.json --out o " + std::string(robustness::kTinyRun), "TableClean");
  ws.jsonCopy("experiments/wiping/nominal.json", "wipe.json", {"tree=" + robustness::shipped("experiments/trees/peg_ring.xml")});
  ws.expectRefused("run wipe.json --out o --quiet", "peg_ring.xml:");
  // A tree file on its own must build against one task's nodes: one leaf of each task is refused.
  std::string tree = test_support::readAll(robustness::shipped("experiments/trees/peg_ring.xml"));
  const auto at = tree.find("<AtApproachPose");
  REQUIRE(at != std::string::npos);
  tree.insert(at, "<TableClean/>");
  ws.write("mixed.xml", tree);
  ws.expectRefused("validate mixed.xml", "mixed.xml: the tree uses the nodes of several tasks");
  ws.expectRefused("tree mixed.xml", "several tasks");
  CHECK(ws.harness("validate " + sh(wiping_tree)).exit_code == 0);
}

TEST_CASE("a tree period that is no whole number of physics steps is refused before the run starts") {
  Workspace ws;
  ws.jsonCopy(kExperiment, "exp.json");
  // 300 Hz on a 1 ms step: 3.33 steps per tick. Checked when the batch is planned, not in the run's child.
  ws.expectRefused("run exp.json --out o --set bt_rate_hz=300 " + std::string(robustness::kTinyRun),
                   "key 'bt_rate_hz': the BT period must be a whole number of physics steps");
  ws.jsonCopy(kExperiment, "exp300.json", {"bt_rate_hz=300"});
  ws.expectRefused("validate exp300.json", "bt_rate_hz");
}

TEST_CASE("physically implausible world values are rejected with their range") {
  Workspace ws;
  const std::pair<std::string, std::string> cases[] = {
      {"flange.start_position_m=[0.5, 0, -0.1]", "not above the table top"},
      {"flange.mass_kg=1e-12", "expected a mass in (1e-09, 1e+06) kg"},
      {"tool.mass_kg=1e7", "expected a mass in (1e-09, 1e+06) kg"},
      {"ring.mass_kg=0", "expected a mass in"},
      {"impedance.stiffness_n_per_m=[1e9, 5000, 5000]", "stable for K < 4 m / dt^2 = 4.8e+06 N/m"},
      // Issue 29's classes: values no range caught, each refused with the physics behind its bound.
      {"gravity_m_per_s2=[0, 0, -1e9]", "key 'gravity_m_per_s2': |g| = 1e+09 m/s^2 is beyond 100 m/s^2"},
      {"materials.steel.linear_stiffness_n_per_m=1e300", "key 'materials.steel.linear_stiffness_n_per_m': stiffness 1e+300 N/m"},
      {"materials.steel.linear_stiffness_n_per_m=2e12", "beyond any material (at most 1e+12 N/m)"},
      {"materials.wood.hc_stiffness_n_per_m_pow_n=1e300", "N at 1 mm of penetration, beyond any material"},
      {"materials.wood.hc_damping_s_per_m=1e300", "key 'materials.wood.hc_damping_s_per_m': expected a number in [0, 10000]"},
      {"table.size_m=[1e-9, 1, 0.05]", "key 'table.size_m': a size of 1e-09 m is outside [0.0001, 100] m"},
      {"ring.height_m=1e9", "key 'ring.height_m': a size of 1e+09 m"},
      {"tool.diameter_m=1e-7", "key 'tool.diameter_m': a size of 1e-07 m"},
  };
  for (const auto& [assignment, fragment] : cases) {
    ws.jsonCopy(kWorld, "world.json", {assignment});
    ws.expectRefused("validate world.json", fragment);
  }
  ws.jsonCopy(kExperiment, "exp.json");
  ws.expectRefused("run exp.json --out o --set world.impedance.stiffness_n_per_m=[1e9,1,1]",
                   "peg_ring.json: key 'impedance.stiffness_n_per_m': stiffness 1e+09 N/m is beyond");
  // The shipped worlds are plausible.
  for (const char* w : {"worlds/peg_ring.json", "worlds/tabletop.json"}) CHECK(ws.harness("validate " + sh(robustness::shipped(w))).exit_code == 0);
}

TEST_CASE("a demo whose columns repeat a name is rejected") {
  Workspace ws;
  ws.write("twice.csv", "t,x,y,x\n0,0,0,0\n0.1,1,1,1\n0.2,2,2,2\n0.3,3,3,3\n");
  ws.expectRefused("fit twice.csv --out s.json --method lwr", "twice.csv:1: key 'x': column name given twice");
  ws.write("t_twice.csv", "t,t\n0,0\n0.1,1\n0.2,2\n");
  ws.expectRefused("fit t_twice.csv --out s.json --method lwr", "column name given twice");
}

TEST_CASE("a BLS model whose matrices disagree with its config is rejected") {
  Workspace ws;
  // A model small enough to write by hand: 1 input, 1 window of 2 nodes, no enhancement nodes, 1 output.
  const std::string model = R"({"kind": "bls_model", "format_version": 1,
    "config": {"feature_windows": WINDOWS, "nodes_per_window": NODES, "enhancement_nodes": 0, "sparse_autoencoder": false},
    "normalizer": {"mean": [0], "scale": [1]},
    "feature_windows": [{"weights_t": [[1, 0], [0, 1]], "low": [0, 0], "range": [1, 1]}],
    "enhancement_groups": [],
    "weights": [[1], [1]],
    "samples": {"inputs": [[0.5]], "targets": [[1]]},
    "inverse_gram": [[1, 0], [0, 1]]})";
  const auto with = [&](const std::string& windows, const std::string& nodes) {
    std::string m = model;
    m.replace(m.find("WINDOWS"), 7, windows);
    m.replace(m.find("NODES"), 5, nodes);
    return m;
  };
  ws.write("good.json", with("1", "2"));
  const auto ok = ws.harness("validate good.json");
  INFO(ok.output);
  CHECK(ok.exit_code == 0);
  ws.write("windows.json", with("3", "2"));
  ws.expectRefused("validate windows.json", "expected 3 windows (config.feature_windows), found 1");
  ws.write("nodes.json", with("1", "5"));
  ws.expectRefused("validate nodes.json", "expected 5 rows (config.nodes_per_window), found 2");
}

TEST_CASE("validate knows every file kind the project ships") {
  Workspace ws;
  std::vector<std::string> files;
  for (const char* dir : {"worlds", "experiments"})
    for (const auto& e : robustness::fs::recursive_directory_iterator(robustness::shipped(dir))) {
      const std::string ext = e.path().extension().string();
      // A ROS package's manifest (worlds/robots/*_description/package.xml) is the package's, not a harness file.
      if (e.is_regular_file() && (ext == ".json" || ext == ".xml" || ext == ".csv") && e.path().filename() != "package.xml")
        files.push_back(e.path().string());
    }
  REQUIRE(files.size() > 10);
  for (const auto& f : files) {
    const auto r = ws.harness("validate " + sh(f));
    INFO(f << ": " << r.output);
    CHECK(r.exit_code == 0);
  }
}

TEST_CASE("documents nested beyond any real file are refused, not recursed into") {
  Workspace ws;
  ws.write("deep.json", "{\"kind\": \"world\", \"a\": " + std::string(100000, '[') + std::string(100000, ']') + "}");
  ws.expectRefused("validate deep.json", "deep.json: key 'a[0][0]");
  ws.expectRefused("validate deep.json", "nested deeper than 256 levels");
}

TEST_CASE("table, compare and plot on a malformed summary name it") {
  Workspace ws;
  ws.write("r/summary.json", R"({"kind": "result", "groups": [{"name": "bls", "table": {"checkpoints": "many"}}]})");
  ws.write("s/summary.json", R"({"kind": "result", "groups": 3})");
  for (const char* cmd : {"table r", "table --paper r", "compare r r", "plot r"})
    ws.expectRefused(cmd, "r/summary.json: not a summary written by harness run");
  ws.expectRefused("table s", "s/summary.json: not a summary written by harness run: a number where an object or a list");
  ws.expectRefused("validate s/summary.json", "s/summary.json: not a summary written by harness run");
}

TEST_CASE("a summary whose intervals are shorter than its means is refused, not read past their end") {
  // A fuzz finding: the table read ci95[k][1] of a one-element interval (undefined behaviour, caught by UBSan).
  Workspace ws;
  ws.write("r/summary.json", R"({"kind": "result", "groups": [{"name": "bls",
    "table": {"checkpoints": [0], "mean_attempts": [3.0], "ci95": [[2.0]], "per_seed": [[3.0]]},
    "curve": {"mean_attempts": [3.0], "ci95": [[2.0]]}}]})");
  ws.write("q/summary.json", R"({"kind": "result", "groups": [{"name": "bls",
    "table": {"checkpoints": [0, 5], "mean_attempts": [3.0, 2.0], "ci95": [[2.0, 4.0]], "per_seed": [[3.0], [2.0]]},
    "curve": {"mean_attempts": [3.0, 2.0], "ci95": [[2.0, 4.0]]}}]})");
  for (const char* cmd : {"table r", "compare r r", "plot r", "table q", "compare q q", "plot q"})
    ws.expectRefused(cmd, "summary.json: not a summary written by harness run");
}

TEST_CASE("a path the OS will not look up is bad input naming its key, not a library exception") {
  // fuzz_experiment's finding: a 700-byte segment (NAME_MAX is 255) made std::filesystem throw
  // "file name too long" past the parser.
  Workspace ws;
  const std::string long_segment(700, 'a');
  ws.jsonCopy(kExperiment, "exp.json", {"tree=" + long_segment + "/peg_ring.xml"});
  ws.expectRefused("validate exp.json", "key 'tree': cannot be looked up (file name too long)");
  ws.expectRefused("run exp.json --out o " + std::string(robustness::kTinyRun), "key 'tree'");
  ws.expectRefused("table " + long_segment, "not a result directory");
  ws.expectRefused("validate " + long_segment + ".json", "cannot be looked up: file name too long");
}
