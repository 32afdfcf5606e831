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

/// Held (shared) by each worker thread of a multi-threaded batch for as long as it runs parent-side code.
/// runIsolated lets go of it only while it blocks on its child (read, waitpid), and forks while holding
/// it exclusively. So at a fork every other worker is parked in a system call, holding no lock that the
/// child could inherit locked: malloc's, stdio's, or a sanitizer's allocator (GCC 12's AddressSanitizer
/// deadlocked children forked while another worker allocated). One per thread, not nested.
class ParentActivity {
 public:
  ParentActivity();
  ~ParentActivity();
  ParentActivity(const ParentActivity&) = delete;
  ParentActivity& operator=(const ParentActivity&) = delete;
};

/// Runs `run_one(ctx)` in a child process and waits. Forwards trial reports to ctx.trial_done. Throws
/// std::runtime_error with the child's exception message, or "run crashed: signal N (name)", and
/// common::InputError for the child's bad-input error.
void runIsolated(const RunFunction& run_one, const RunContext& ctx);

}  // namespace harness::batch
