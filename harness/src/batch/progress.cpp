#include "harness/batch/progress.hpp"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <sstream>

namespace harness::batch {
namespace {

double steadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

double etaSeconds(const ProgressCounts& c) {
  const long long measured = c.trials_done - c.trials_resumed;
  if (measured <= 0 || c.elapsed_s <= 0) return -1;
  const long long left = c.trials_total - c.trials_done;
  return left <= 0 ? 0.0 : c.elapsed_s * double(left) / double(measured);
}

std::string formatDuration(double seconds) {
  const long long s = std::llround(std::max(0.0, seconds));
  char buf[32];
  if (s < 60) std::snprintf(buf, sizeof buf, "%llds", s);
  else if (s < 3600) std::snprintf(buf, sizeof buf, "%lldm%02llds", s / 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%lldh%02lldm", s / 3600, (s % 3600) / 60);
  return buf;
}

std::string formatProgress(const ProgressCounts& c) {
  std::ostringstream s;
  const double pct = c.trials_total > 0 ? 100.0 * double(c.trials_done) / double(c.trials_total) : 100.0;
  char p[16];
  std::snprintf(p, sizeof p, "%.1f%%", pct);
  s << "runs " << c.runs_done << '/' << c.runs_total << "  trials " << c.trials_done << '/' << c.trials_total << " ("
    << p << ")  errors " << c.errors << "  elapsed " << formatDuration(c.elapsed_s);
  const double eta = etaSeconds(c);
  s << "  ETA " << (eta < 0 ? std::string("--") : formatDuration(eta));
  return s.str();
}

bool stderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

ProgressReporter::ProgressReporter(std::ostream& out, bool enabled, std::size_t runs_total, long long trials_total,
                                   Clock clock, double min_interval_s)
    : out_(out), enabled_(enabled), clock_(clock ? std::move(clock) : Clock(steadySeconds)),
      min_interval_s_(min_interval_s), start_s_(clock_()) {
  counts_.runs_total = runs_total;
  counts_.trials_total = trials_total;
}

void ProgressReporter::resumed(std::size_t runs, long long trials) {
  const std::lock_guard<std::mutex> lock(mutex_);
  counts_.runs_done += runs;
  counts_.trials_done += trials;
  counts_.trials_resumed += trials;
  drawLocked(false);
}

void ProgressReporter::trialDone(bool error) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++counts_.trials_done;
  counts_.errors += error ? 1 : 0;
  drawLocked(false);
}

void ProgressReporter::runDone(bool failed) {
  const std::lock_guard<std::mutex> lock(mutex_);
  ++counts_.runs_done;
  counts_.errors += failed ? 1 : 0;
  drawLocked(false);
}

void ProgressReporter::finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!enabled_) return;
  drawLocked(true);
  out_ << '\n' << std::flush;
}

ProgressCounts ProgressReporter::counts() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  ProgressCounts c = counts_;
  c.elapsed_s = clock_() - start_s_;
  return c;
}

void ProgressReporter::drawLocked(bool force) {
  if (!enabled_) return;
  const double now = clock_();
  if (!force && now - last_draw_s_ < min_interval_s_) return;
  last_draw_s_ = now;
  counts_.elapsed_s = now - start_s_;
  // Carriage return and erase-to-end-of-line: the line is redrawn in place on a terminal.
  out_ << '\r' << formatProgress(counts_) << "\x1b[K" << std::flush;
}

}  // namespace harness::batch
