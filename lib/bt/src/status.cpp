#include "bt/status.hpp"

#include "bt/node.hpp"

namespace bt {

const char* toString(Status status) noexcept {
  switch (status) {
    case Status::Idle: return "IDLE";
    case Status::Running: return "RUNNING";
    case Status::Success: return "SUCCESS";
    case Status::Failure: return "FAILURE";
    case Status::Skipped: return "SKIPPED";
  }
  return "?";
}

bool parseStatus(const std::string& text, Status& out) noexcept {
  for (Status s : {Status::Idle, Status::Running, Status::Success, Status::Failure, Status::Skipped}) {
    if (text == toString(s)) {
      out = s;
      return true;
    }
  }
  return false;
}

const char* toString(NodeCategory category) noexcept {
  switch (category) {
    case NodeCategory::Action: return "Action";
    case NodeCategory::Condition: return "Condition";
    case NodeCategory::Control: return "Control";
    case NodeCategory::Decorator: return "Decorator";
    case NodeCategory::SubTree: return "SubTree";
  }
  return "?";
}

}  // namespace bt
