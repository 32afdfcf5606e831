#pragma once
// Progress of a batch on stderr: runs and trials done, errors, elapsed time and ETA, redrawn in place.
// Silent when stderr is not a terminal (logs, CI, Slurm output files) or with --quiet.
//
// ETA = trials left × (elapsed / trials done in this invocation). Trials kept from an earlier invocation
// (--resume) count as done but not towards the rate, so a resumed batch does not promise too much.
#include <cstddef>
#include <functional>
#include <iosfwd>
#include <mutex>
#include <string>

namespace harness::batch {

struct ProgressCounts {
  std::size_t runs_done = 0, runs_total = 0;
  long long trials_done = 0, trials_total = 0;
  long long trials_resumed = 0;  ///< of trials_done, those kept from an earlier invocation
  long long errors = 0;          ///< trials recorded with an error, plus failed runs
  double elapsed_s = 0;
};

/// Seconds left, or a negative number when nothing has been measured yet.
double etaSeconds(const ProgressCounts& c);
/// "42s", "3m07s", "2h05m".
std::string formatDuration(double seconds);
/// One line: "runs 3/20  trials 150/2000 (7.5%)  errors 0  elapsed 1m05s  ETA 13m20s".
std::string formatProgress(const ProgressCounts& c);

/// Whether stderr is a terminal (isatty).
bool stderrIsTerminal();

/// Thread-safe; called from the workers. Redraws at most every `min_interval_s`, and once at the end.
class ProgressReporter {
 public:
  using Clock = std::function<double()>;  ///< monotonic seconds
  ProgressReporter(std::ostream& out, bool enabled, std::size_t runs_total, long long trials_total,
                   Clock clock = {}, double min_interval_s = 0.25);

  void resumed(std::size_t runs, long long trials);  ///< work kept from an earlier invocation
  void trialDone(bool error);
  void runDone(bool failed);
  /// Final redraw and newline (nothing when disabled).
  void finish();
  ProgressCounts counts() const;

 private:
  void drawLocked(bool force);
  std::ostream& out_;
  bool enabled_;
  Clock clock_;
  double min_interval_s_;
  double start_s_;
  double last_draw_s_ = -1e300;
  ProgressCounts counts_;
  mutable std::mutex mutex_;
};

}  // namespace harness::batch
