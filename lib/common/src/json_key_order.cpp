#include "common/json_key_order.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "common/json_file.hpp"

namespace common {

std::vector<std::string> keysInFileOrder(const std::string& path, const std::string& json_pointer) {
  const std::string text = readTextFile(path);
  nlohmann::ordered_json doc;
  try {
    doc = nlohmann::ordered_json::parse(text);
  } catch (const nlohmann::ordered_json::exception&) {
    parseJsonText(text, path);  // throws the InputError with line:column
    throw;                      // not reached: parseJsonText rejects at least what ordered_json does
  }
  const nlohmann::ordered_json::json_pointer where(json_pointer);
  if (!doc.contains(where) || !doc.at(where).is_object()) return {};
  std::vector<std::string> keys;
  for (const auto& item : doc.at(where).items()) keys.push_back(item.key());
  return keys;
}

std::vector<std::string> arrangeInOrder(const std::vector<std::string>& keys,
                                        const std::vector<std::string>& file_order) {
  const auto has = [](const std::vector<std::string>& v, const std::string& k) {
    return std::find(v.begin(), v.end(), k) != v.end();
  };
  std::vector<std::string> out;
  for (const auto& k : file_order)
    if (has(keys, k) && !has(out, k)) out.push_back(k);
  for (const auto& k : keys)
    if (!has(out, k)) out.push_back(k);
  return out;
}

}  // namespace common
