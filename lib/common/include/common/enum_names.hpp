#pragma once
// One name table per enum, used by the JSON readers, the writers and the CLI alike, so that a value is
// spelled the same in files, flags, messages and --help. Convention: snake_case ("ceres_trajectory").
//
//   inline constexpr common::EnumNames<FitMethod, 4> kFitMethodNames{{
//       {FitMethod::lwr, "lwr"}, {FitMethod::ceres, "ceres"}, {FitMethod::ceres_trajectory, "ceres_trajectory"},
//       {FitMethod::ceres_trajectory, "ceres-trajectory"}}};   // an older spelling, still read
//
// The first entry of a value is its name (written to files, shown in messages and --help); later entries
// of the same value are older spellings that committed files may still contain: read, never written.
#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace common {

template <class E>
struct EnumName {
  E value;
  const char* name;
};

template <class E, std::size_t N>
using EnumNames = std::array<EnumName<E>, N>;

/// The name of `value` (its first entry); "?" for a value the table lacks (a programming error).
template <class E, std::size_t N>
constexpr const char* enumName(const EnumNames<E, N>& names, E value) {
  for (const auto& n : names)
    if (n.value == value) return n.name;
  return "?";
}

/// The value spelled `text` (its name or an older spelling), or nothing.
template <class E, std::size_t N>
std::optional<E> parseEnum(const EnumNames<E, N>& names, std::string_view text) {
  for (const auto& n : names)
    if (text == n.name) return n.value;
  return std::nullopt;
}

/// The names (no older spellings), each in quotes, joined by ", ": "'lwr', 'ceres', 'ceres_trajectory'".
template <class E, std::size_t N>
std::string enumChoices(const EnumNames<E, N>& names) {
  std::string out;
  for (const auto& n : names) {
    if (std::string_view(enumName(names, n.value)) != n.name) continue;  // an older spelling
    if (!out.empty()) out += ", ";
    out += '\'';
    out += n.name;
    out += '\'';
  }
  return out;
}

/// The value of `what` spelled `text`; std::invalid_argument naming the names otherwise.
template <class E, std::size_t N>
E parseEnumOrThrow(const EnumNames<E, N>& names, std::string_view text, std::string_view what) {
  if (const auto value = parseEnum(names, text)) return *value;
  throw std::invalid_argument("unknown " + std::string(what) + " '" + std::string(text) + "' (expected one of " +
                              enumChoices(names) + ")");
}

/// The value of string `key` of a common::JsonReader (a template parameter, so that the tables do not pull
/// the JSON library into every header that declares one); an InputError names the key, what was found
/// and the names expected.
template <class Reader, class E, std::size_t N>
E readEnum(const Reader& reader, const std::string& key, const EnumNames<E, N>& names) {
  const std::string text = reader.string(key);
  if (const auto value = parseEnum(names, text)) return *value;
  throw reader.error(key, "expected one of " + enumChoices(names) + ", found '" + text + "'");
}

template <class Reader, class E, std::size_t N>
E readEnum(const Reader& reader, const std::string& key, const EnumNames<E, N>& names, E fallback) {
  return reader.has(key) ? readEnum(reader, key, names) : fallback;
}

}  // namespace common
