// Sharding: the shards of a batch, merged, are the unsharded batch byte for byte; bad merges are refused.
#include <catch2/catch.hpp>

#include <filesystem>
#include <sstream>

#include "batch_test_fixture.hpp"
#include "common/input_error.hpp"
#include "harness/batch/merge.hpp"
#include "support/run_command.hpp"

using namespace harness::batch;
using test_support::readAll;
namespace fs = std::filesystem;

namespace {

const char* kMergeSweep = R"(, "sweep": {"touch.speed_m_per_s": [0.05, 0.1], "touch.trials": [2, 3]})";

void runShard(const std::string& exp, const std::string& out, const std::string& shard, bool resume = false) {
  auto o = batch_test::options(exp, out, 2);
  if (!shard.empty()) o.shard = parseShard(shard);
  o.resume = resume;
  std::ostringstream progress;
  runBatch(o, progress);
}

std::map<std::string, std::string> runFiles(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir + "/runs")) files[e.path().filename().string()] = readAll(e.path().string());
  return files;
}

}  // namespace

TEST_CASE("merged shards are byte-identical to the unsharded batch") {
  test_support::TempDir dir;
  const auto exp = batch_test::writeExperiment(dir, kMergeSweep);
  runShard(exp, dir.file("whole"), "");
  for (int n : {1, 2, 5, 13}) {  // 13 > the 12 runs: some shards are empty
    std::vector<std::string> shards;
    for (int k = n; k >= 1; --k) {  // any order on the command line
      shards.push_back(dir.file("s" + std::to_string(n) + "_" + std::to_string(k)));
      runShard(exp, shards.back(), std::to_string(k) + "/" + std::to_string(n));
    }
    const std::string merged = dir.file("merged" + std::to_string(n));
    const auto report = mergeShards(shards, merged);
    INFO("shards " << n);
    CHECK(report.runs == 12);
    CHECK(readAll(merged + "/summary.json") == readAll(dir.file("whole/summary.json")));
    CHECK(readAll(merged + "/table.md") == readAll(dir.file("whole/table.md")));
    CHECK(runFiles(merged) == runFiles(dir.file("whole")));
  }
}

TEST_CASE("merge refuses missing duplicate foreign or unfinished shards") {
  test_support::TempDir dir;
  const auto exp = batch_test::writeExperiment(dir, kMergeSweep);
  runShard(exp, dir.file("a1"), "1/3");
  runShard(exp, dir.file("a2"), "2/3");
  runShard(exp, dir.file("a3"), "3/3");
  CHECK_THROWS_WITH(mergeShards({dir.file("a1"), dir.file("a2")}, dir.file("m1")),
                    Catch::Matchers::Contains("shard 3/3 is missing"));
  CHECK_THROWS_WITH(mergeShards({dir.file("a1"), dir.file("a2"), dir.file("a2")}, dir.file("m2")),
                    Catch::Matchers::Contains("given twice"));
  // A shard of another batch (other seeds).
  auto o = batch_test::options(exp, dir.file("b3"), 1);
  o.shard = parseShard("3/3");
  o.seeds = tasks::parseSeedRange("1..2");
  std::ostringstream progress;
  runBatch(o, progress);
  CHECK_THROWS_WITH(mergeShards({dir.file("a1"), dir.file("a2"), dir.file("b3")}, dir.file("m3")),
                    Catch::Matchers::Contains("seeds differs"));
  // An unfinished shard: one of its logs lost its last record.
  const auto log = fs::directory_iterator(dir.file("a2/runs"))->path().string();
  const std::string text = readAll(log);
  std::ofstream(log, std::ios::binary | std::ios::trunc) << text.substr(0, text.size() - 10);
  CHECK_THROWS_WITH(mergeShards({dir.file("a1"), dir.file("a2"), dir.file("a3")}, dir.file("m4")),
                    Catch::Matchers::Contains("--resume --shard 2/3"));
  CHECK_FALSE(fs::exists(dir.file("m4")));
  // After resuming the shard the merge goes through.
  runShard(exp, dir.file("a2"), "2/3", true);
  CHECK(mergeShards({dir.file("a1"), dir.file("a2"), dir.file("a3")}, dir.file("m4")).runs == 12);
  CHECK_THROWS_WITH(mergeShards({dir.file("a1"), dir.file("a2"), dir.file("a3")}, dir.file("m4")),
                    Catch::Matchers::Contains("already holds a batch"));
}

TEST_CASE("harness merge reports bad input on one line with exit 2") {
  test_support::TempDir dir;
  const auto r = test_support::runHarness("merge '" + dir.file("nowhere") + "' --out '" + dir.file("m") + "'");
  CHECK(r.exit_code == 2);
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  CHECK_THAT(r.output, Catch::Matchers::Contains("batch.json"));
}
