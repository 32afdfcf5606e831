#pragma once
// A run in a child process (fork), so that a crash inside it — a segfault in the physics, an abort — is
// recorded as that run's failure and the batch goes on, instead of taking every other run down with it.
//
// The child runs the run function and reports to the parent through a pipe: one byte per trial ('t', or
// 'e' for a trial with an error), then the outcome ('X' + message for an exception, 'I' + message for
// bad input). The child dies with the worker thread that forked it (PR_SET_PDEATHSIG), so a kill -9 of
// the batch leaves no orphan writing into a log that --resume is about to redo.
#include "harness/batch/batch_runner.hpp"

namespace harness::batch {

/// Runs `run_one(ctx)` in a child process and waits. Forwards trial reports to ctx.trial_done. Throws
/// std::runtime_error with the child's exception message, or "run crashed: signal N (name)", and
/// common::InputError for the child's bad-input error.
void runIsolated(const RunFunction& run_one, const RunContext& ctx);

}  // namespace harness::batch
