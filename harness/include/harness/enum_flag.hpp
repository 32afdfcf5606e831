#pragma once
// A CLI11 validator for a flag whose value is an enum's name (common/enum_names.hpp): the same table as the
// files, so a value is spelled the same in both. Older spellings are accepted and replaced by the name, so
// attach it with ->transform(): CLI11 runs a ->check() on a copy and drops the replacement.
#include <CLI/CLI.hpp>

#include "common/enum_names.hpp"

namespace harness {

template <class E, std::size_t N>
CLI::Validator enumFlag(const common::EnumNames<E, N>& names) {
  return CLI::Validator(
      [names](std::string& value) -> std::string {
        const auto parsed = common::parseEnum(names, value);
        if (!parsed) return "expected one of " + common::enumChoices(names) + ", found '" + value + "'";
        value = common::enumName(names, *parsed);
        return {};
      },
      "{" + common::enumChoices(names) + "}");
}

}  // namespace harness
