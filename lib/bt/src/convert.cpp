#include "bt/convert.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace bt {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\n' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\n' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

bool parseDouble(std::string_view text, double& out) {
  text = trim(text);
  if (text.empty()) return false;
  const std::string copy(text);  // strtod needs a terminator; only at tree creation
  char* end = nullptr;
  const double v = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || !std::isfinite(v)) return false;
  out = v;
  return true;
}

template <int N>
bool parseVector(std::string_view text, Eigen::Matrix<double, N, 1>& out) {
  Eigen::Matrix<double, N, 1> v;
  for (int i = 0; i < N; ++i) {
    const auto sep = text.find(';');
    const bool last = i == N - 1;
    if (last != (sep == std::string_view::npos)) return false;  // exactly N parts
    if (!parseDouble(text.substr(0, sep), v[i])) return false;
    if (!last) text.remove_prefix(sep + 1);
  }
  out = v;
  return true;
}

std::string printDouble(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

}  // namespace

bool Convert<double>::parse(std::string_view text, double& out) { return parseDouble(text, out); }
std::string Convert<double>::print(const double& value) { return printDouble(value); }

bool Convert<int>::parse(std::string_view text, int& out) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  int v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) return false;
  out = v;
  return true;
}
std::string Convert<int>::print(const int& value) { return std::to_string(value); }

bool Convert<long long>::parse64(std::string_view text, long long& out) {
  text = trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  long long v = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size()) return false;
  out = v;
  return true;
}

bool Convert<bool>::parse(std::string_view text, bool& out) {
  text = trim(text);
  if (text == "true" || text == "True" || text == "TRUE" || text == "1") return out = true, true;
  if (text == "false" || text == "False" || text == "FALSE" || text == "0") return out = false, true;
  return false;
}
std::string Convert<bool>::print(const bool& value) { return value ? "true" : "false"; }

bool Convert<std::string>::parse(std::string_view text, std::string& out) {
  out.assign(text.data(), text.size());
  return true;
}
std::string Convert<std::string>::print(const std::string& value) { return value; }

bool Convert<Eigen::Vector2d>::parse(std::string_view text, Eigen::Vector2d& out) { return parseVector<2>(text, out); }
std::string Convert<Eigen::Vector2d>::print(const Eigen::Vector2d& v) {
  return printDouble(v.x()) + ";" + printDouble(v.y());
}

bool Convert<Eigen::Vector3d>::parse(std::string_view text, Eigen::Vector3d& out) { return parseVector<3>(text, out); }
std::string Convert<Eigen::Vector3d>::print(const Eigen::Vector3d& v) {
  return printDouble(v.x()) + ";" + printDouble(v.y()) + ";" + printDouble(v.z());
}

}  // namespace bt
