#pragma once
// The four states of a behavior-tree node (paper Table I plus Idle, as in BehaviorTree.CPP v4).
#include <cstdint>
#include <stdexcept>
#include <string>

namespace bt {

/// Skipped is only ever returned by a tick (a `_skipIf`, `_while`, SkipUnlessUpdated, RunOnce): the node
/// itself stays Idle, and the parent moves on as if the child were not there (BehaviorTree.CPP v4).
enum class Status : std::uint8_t { Idle, Running, Success, Failure, Skipped };

/// "IDLE", "RUNNING", "SUCCESS", "FAILURE", "SKIPPED" (BehaviorTree.CPP's spelling, used in traces).
const char* toString(Status status) noexcept;

/// Parses the spelling of toString(); returns false for anything else.
bool parseStatus(const std::string& text, Status& out) noexcept;

inline bool isCompleted(Status status) noexcept {
  return status == Status::Success || status == Status::Failure;
}

/// A node broke the engine's contract at tick time (a Condition returned Running, a node returned Idle,
/// code read a port with the wrong type). A programming error in node code, not bad user input.
class LogicError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace bt
