#pragma once
// Text <-> value conversion for port literals in XML ("0.5", "true", "1;2;3").
// Specialize bt::Convert<T> for your own types to allow literals of them; the primary template
// marks a type as blackboard-only (it can travel through {key} references but has no literal form).
#include <Eigen/Core>
#include <string>
#include <string_view>
#include <typeinfo>

namespace bt {

template <class T>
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
