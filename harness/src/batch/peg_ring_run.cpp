#include "harness/batch/peg_ring_run.hpp"

#include "tasks/peg_ring/record_json.hpp"
#include "tasks/peg_ring/run.hpp"

namespace harness::batch {

RunFunction pegRingRunFunction() {
  return [](const RunContext& ctx) {
    tasks::peg_ring::RunLogWriter writer(ctx.log_path);
    tasks::peg_ring::runPegRing(ctx.group.spec, ctx.group.name, ctx.run.seed,
                                {[&](const tasks::peg_ring::RunHeader& h) {
                                   // The plan's id names the file; the header must say the same.
                                   tasks::peg_ring::RunHeader header = h;
                                   header.run_id = ctx.run.run_id;
                                   writer.write(header);
                                 },
                                 [&](const tasks::peg_ring::TrialRecord& t) {
                                   writer.write(t);
                                   ctx.trial_done(t);
                                 }});
  };
}

}  // namespace harness::batch
