#pragma once
// Text <-> value conversion for port literals in XML ("0.5", "true", "1;2;3").
// Specialize bt::Convert<T> for your own types to allow literals of them; the primary template
// marks a type as blackboard-only (it can travel through {key} references but has no literal form).
#include <Eigen/Core>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>
#include <vector>

#include "bt/status.hpp"

namespace bt {

template <class T, class = void>
struct Convert {
  static constexpr bool kFromText = false;
  static const char* name() { return typeid(T).name(); }
  static bool parse(std::string_view, T&) { return false; }
  static std::string print(const T&) { return "<" + std::string(name()) + ">"; }
};

template <>
struct Convert<double> {
  static constexpr bool kFromText = true;
  static const char* name() { return "double"; }
  static bool parse(std::string_view text, double& out);  ///< finite numbers only
  static std::string print(const double& value);
};

template <>
struct Convert<int> {
  static constexpr bool kFromText = true;
  static const char* name() { return "int"; }
  static bool parse(std::string_view text, int& out);
  static std::string print(const int& value);
};

template <>
struct Convert<long long> {
  static constexpr bool kFromText = true;
  static const char* name() { return "int64"; }
  static bool parse(std::string_view text, long long& out) { return parseInteger(text, out); }
  static std::string print(const long long& value) { return std::to_string(value); }
  /// Decimal integer that fits I, optional sign, surrounding blanks allowed.
  template <class I>
  static bool parseInteger(std::string_view text, I& out) {
    long long v = 0;
    if (!parse64(text, v) || v < static_cast<long long>(std::numeric_limits<I>::lowest()) ||
        (v > 0 && static_cast<unsigned long long>(v) > static_cast<unsigned long long>(std::numeric_limits<I>::max())))
      return false;
    out = static_cast<I>(v);
    return true;
  }
  static bool parse64(std::string_view text, long long& out);
};

template <>
struct Convert<bool> {
  static constexpr bool kFromText = true;
  static const char* name() { return "bool"; }
  static bool parse(std::string_view text, bool& out);  ///< true/false, True/False, TRUE/FALSE, 1/0
  static std::string print(const bool& value);
};

template <>
struct Convert<std::string> {
  static constexpr bool kFromText = true;
  static const char* name() { return "string"; }
  static bool parse(std::string_view text, std::string& out);
  static std::string print(const std::string& value);
};

template <>
struct Convert<Eigen::Vector2d> {
  static constexpr bool kFromText = true;
  static const char* name() { return "Vector2d"; }
  static bool parse(std::string_view text, Eigen::Vector2d& out);  ///< "x;y"
  static std::string print(const Eigen::Vector2d& value);
};

template <>
struct Convert<Eigen::Vector3d> {
  static constexpr bool kFromText = true;
  static const char* name() { return "Vector3d"; }
  static bool parse(std::string_view text, Eigen::Vector3d& out);  ///< "x;y;z"
  static std::string print(const Eigen::Vector3d& value);
};

}  // namespace bt

namespace bt {

/// "SUCCESS", "FAILURE", "SKIPPED", "RUNNING", "IDLE" (ports such as Loop's if_empty, Precondition's else).
template <>
struct Convert<Status> {
  static constexpr bool kFromText = true;
  static const char* name() { return "NodeStatus"; }
  static bool parse(std::string_view text, Status& out) { return parseStatus(std::string(text), out); }
  static std::string print(const Status& value) { return toString(value); }
};

/// Enums: an integer literal, or (resolved by the tree builder) a name registered with
/// Factory::registerScriptingEnum.
template <class T>
struct Convert<T, std::enable_if_t<std::is_enum_v<T>>> {
  static constexpr bool kFromText = true;
  static const char* name() { return typeid(T).name(); }
  static bool parse(std::string_view text, T& out) {
    std::underlying_type_t<T> v{};
    if (!Convert<long long>::parseInteger(text, v)) return false;
    out = static_cast<T>(v);
    return true;
  }
  static std::string print(const T& value) { return std::to_string(static_cast<long long>(value)); }
};

/// Vectors of the types above, written "1;2;3" as in BehaviorTree.CPP (an empty text is an empty vector).
template <class T>
struct Convert<std::vector<T>, std::enable_if_t<Convert<T>::kFromText>> {
  static constexpr bool kFromText = true;
  static const char* name() {
    static const std::string n = std::string("vector<") + Convert<T>::name() + ">";
    return n.c_str();
  }
  static bool parse(std::string_view text, std::vector<T>& out) {
    std::vector<T> v;
    while (!text.empty()) {
      const auto sep = text.find(';');
      T item{};
      if (!Convert<T>::parse(text.substr(0, sep), item)) return false;
      v.push_back(std::move(item));
      if (sep == std::string_view::npos) break;
      text.remove_prefix(sep + 1);
    }
    out = std::move(v);
    return true;
  }
  static std::string print(const std::vector<T>& value) {
    std::string out;
    for (std::size_t i = 0; i < value.size(); ++i) out += (i ? ";" : "") + Convert<T>::print(value[i]);
    return out;
  }
};

}  // namespace bt
