// The script parser and evaluator: any text is parsed (a SyntaxError must point inside the text), bound to
// a blackboard with entries of every scriptable type and evaluated (an InputError is the answer to a type
// error); then the same text as a `_skipIf` attribute and as a Script node goes through the XML reader,
// which must reject exactly what the parser rejects, with a line and a column.
#include "bt/bt.hpp"
#include "fuzz_support.hpp"

namespace {

std::string xmlEscaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string code = fuzz::text(data, size);
  bool parses = true;
  try {
    std::unique_ptr<bt::script::Program> program = bt::script::Program::parse(code);
    bt::Blackboard root;
    bt::Blackboard bb(&root);
    bb.set("i", 3);
    bb.set("x", 0.5);
    bb.set("flag", true);
    bb.set("s", std::string("text"));
    bb.set("v", Eigen::Vector3d(1, 2, 3));
    root.set("total", 7);
    try {
      program->bind(bb, {{"RED", 1}, {"BLUE", 2}});
      for (int k = 0; k < 2; ++k) (void)program->evaluate();
    } catch (const bt::script::SyntaxError& e) {
      fuzz::check(e.offset() <= code.size(), "bind error offset past the end of the script");
    } catch (const common::InputError& e) {  // a run-time error: one line, like every InputError
      fuzz::check(std::string(e.what()).find('\n') == std::string::npos, "InputError message is not one line");
    }
  } catch (const bt::script::SyntaxError& e) {
    parses = false;
    fuzz::check(e.offset() <= code.size(), "syntax error offset past the end of the script");
  }
  // Attribute values cannot carry every byte (tinyxml2 normalizes some): only check text it keeps.
  if (!common::isValidUtf8(code) || code.find_first_of("\r\t\n") != std::string::npos || code.find('\0') != std::string::npos)
    return 0;
  static const bt::Factory factory;
  const std::string xml = "<root BTCPP_format=\"4\"><BehaviorTree><Sequence>\n<Script code=\"" + xmlEscaped(code) +
                          "\"/>\n<AlwaysSuccess _skipIf=\"" + xmlEscaped(code) + "\"/></Sequence></BehaviorTree></root>";
  try {
    bt::Tree tree = factory.createTreeFromText(xml, "fuzz.xml");
    fuzz::check(parses, "the XML reader accepted a script the parser rejects");
    for (int k = 0; k < 3; ++k) tree.tickOnce();
  } catch (const common::InputError& e) {
    const std::string what = e.what();
    fuzz::check(what.find('\n') == std::string::npos, "InputError message is not one line");
    if (!parses) fuzz::check(e.where().line == 2 && e.where().column >= 1, "a syntax error without line 2 and a column");
  }
  return 0;
}
