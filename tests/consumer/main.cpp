// Uses the installed libraries through their public headers only.
#include <common/json_file.hpp>
#include <iostream>

int main() {
  const common::Json doc = common::parseJsonText(R"({"kind": "demo", "k": 2})", "inline");
  common::JsonReader reader(doc, "inline");
  reader.string("kind");
  std::cout << reader.integer("k") * 21 << '\n';
  return 0;
}
