#pragma once
// The run function of the peg-ring task for runBatch: tasks::peg_ring::runPegRing with its records
// appended to the run's log (flushed per record) and each trial reported to the progress line.
#include "harness/batch/batch_runner.hpp"

namespace harness::batch {

RunFunction pegRingRunFunction();

}  // namespace harness::batch
