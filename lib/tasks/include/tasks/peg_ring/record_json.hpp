#pragma once
// JSON (one object per line) for the records of a peg-ring run, and the run log writer.
// Doubles are written with shortest round-trip digits, so a record read back is bit-identical.
#include <fstream>
#include <string>

#include "common/json_file.hpp"
#include "tasks/peg_ring/records.hpp"

namespace tasks::peg_ring {

common::Json toJson(const RunHeader& header);
common::Json toJson(const TrialRecord& trial);
RunHeader headerFromJson(const common::Json& j);
TrialRecord trialFromJson(const common::Json& j);

/// The records of one run file. `torn_tail` says the last line was cut (a killed run) and was dropped.
struct RunLog {
  RunHeader header;
  std::vector<TrialRecord> trials;
  bool torn_tail = false;
};

/// Reads runs/<id>.jsonl. Throws common::InputError (file:line) for a malformed line that is not the last.
RunLog readRunLog(const std::string& path);

/// Appends records to a run file, one line each, flushed after every record: a killed run loses at most
/// the trial in flight.
class RunLogWriter {
 public:
  explicit RunLogWriter(const std::string& path);
  void write(const RunHeader& header);
  void write(const TrialRecord& trial);

 private:
  void line(const common::Json& j);
  std::string path_;
  std::ofstream out_;
};

}  // namespace tasks::peg_ring
