#include "tasks/recording/record_selection.hpp"

#include <algorithm>
#include <cctype>

#include "common/input_error.hpp"

namespace tasks {
namespace {

bool parseUnsigned(const std::string& s, unsigned long long& out) {
  if (s.empty() || s.size() > 18 || !std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); }))
    return false;
  out = std::stoull(s);
  return true;
}

}  // namespace

bool RecordSelection::captures(std::uint64_t seed, int insertion) const {
  switch (mode) {
    case Mode::None: return false;
    case Mode::All:
    case Mode::Failed: return true;
    case Mode::First: return insertion < first;
    case Mode::Ids:
      return std::find(ids.begin(), ids.end(), std::make_pair(seed, insertion)) != ids.end();
  }
  return false;
}

bool RecordSelection::keeps(std::uint64_t seed, int insertion, bool success) const {
  return captures(seed, insertion) && (mode != Mode::Failed || !success);
}

RecordSelection parseRecordSelection(const std::string& spec) {
  const auto fail = [&] {
    return common::InputError({"", 0, 0, "--record"}, "'" + spec +
                                                          "' is not a selection: expected none, all, failed, "
                                                          "first:N or SEED:INSERTION[,SEED:INSERTION...]");
  };
  RecordSelection s;
  if (spec == "none") return s;
  if (spec == "all" || spec == "failed") {
    s.mode = spec == "all" ? RecordSelection::Mode::All : RecordSelection::Mode::Failed;
    return s;
  }
  unsigned long long n = 0;
  if (spec.rfind("first:", 0) == 0) {
    if (!parseUnsigned(spec.substr(6), n) || n < 1 || n > 1000000) throw fail();
    s.mode = RecordSelection::Mode::First;
    s.first = static_cast<int>(n);
    return s;
  }
  s.mode = RecordSelection::Mode::Ids;
  std::size_t begin = 0;
  while (begin <= spec.size()) {
    std::size_t end = spec.find(',', begin);
    if (end == std::string::npos) end = spec.size();
    const std::string item = spec.substr(begin, end - begin);
    const std::size_t colon = item.find(':');
    unsigned long long seed = 0, insertion = 0;
    if (colon == std::string::npos || !parseUnsigned(item.substr(0, colon), seed) ||
        !parseUnsigned(item.substr(colon + 1), insertion) || insertion > 1000000)
      throw fail();
    s.ids.emplace_back(seed, static_cast<int>(insertion));
    begin = end + 1;
  }
  return s;
}

std::string toString(const RecordSelection& s) {
  switch (s.mode) {
    case RecordSelection::Mode::None: return "none";
    case RecordSelection::Mode::All: return "all";
    case RecordSelection::Mode::Failed: return "failed";
    case RecordSelection::Mode::First: return "first:" + std::to_string(s.first);
    case RecordSelection::Mode::Ids: break;
  }
  std::string out;
  for (const auto& [seed, insertion] : s.ids)
    out += (out.empty() ? "" : ",") + std::to_string(seed) + ":" + std::to_string(insertion);
  return out;
}

}  // namespace tasks
