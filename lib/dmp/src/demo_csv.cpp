#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "common/input_error.hpp"
#include "common/json_file.hpp"
#include "dmp/demo.hpp"

namespace dmp {
namespace {

std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace

Demo parseDemoCsv(const std::string& text, const std::string& source) {
  auto fail = [&](int line, const std::string& key, const std::string& message) {
    return common::InputError({source, line, 0, key}, message);
  };
  std::stringstream stream(text);
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  while (std::getline(stream, line)) {
    ++line_no;
    if (!trim(line).empty()) {
      header = splitFields(line);
      break;
    }
  }
  if (header.empty()) throw fail(0, "", "empty demo file (expected a header row starting with 't')");
  if (header[0] != "t") throw fail(line_no, "", "first header column must be 't', found '" + header[0] + "'");
  if (header.size() < 2) throw fail(line_no, "", "need at least one position column after 't'");
  Demo demo;
  demo.source = source;
  demo.columns.assign(header.begin() + 1, header.end());
  // Column names end up in skill files (JSON): they must be text, and tell the dimensions apart.
  if (!common::isValidUtf8(line)) throw fail(line_no, "", "the header is not valid UTF-8");
  for (std::size_t c = 0; c < demo.columns.size(); ++c) {
    const std::string& name = demo.columns[c];
    if (name.empty()) throw fail(line_no, "", "empty column name in the header");
    if (name == "t" || std::find(demo.columns.begin(), demo.columns.begin() + static_cast<std::ptrdiff_t>(c), name) !=
                           demo.columns.begin() + static_cast<std::ptrdiff_t>(c))
      throw fail(line_no, name, "column name given twice in the header");
  }
  const auto D = static_cast<Eigen::Index>(demo.columns.size());
  std::vector<double> times, values;
  while (std::getline(stream, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    const auto fields = splitFields(line);
    if (fields.size() != header.size())
      throw fail(line_no, "", "expected " + std::to_string(header.size()) + " values, found " +
                                  std::to_string(fields.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string& field = fields[c];
      char* end = nullptr;
      errno = 0;
      const double value = std::strtod(field.c_str(), &end);
      if (field.empty() || end != field.c_str() + field.size())
        throw fail(line_no, header[c], "expected a number, found '" + field + "'");
      if (!std::isfinite(value) || errno == ERANGE)
        throw fail(line_no, header[c], "value must be finite, found '" + field + "'");
      if (c == 0) {
        if (!times.empty() && !(value > times.back()))
          throw fail(line_no, "t", "time must be strictly increasing (" + field + " after " +
                                       std::to_string(times.back()) + ")");
        times.push_back(value);
      } else {
        values.push_back(value);
      }
    }
  }
  if (times.size() < 3)
    throw fail(line_no, "", "need at least 3 samples, found " + std::to_string(times.size()));
  const auto n = static_cast<Eigen::Index>(times.size());
  demo.t_s = Eigen::Map<const Eigen::VectorXd>(times.data(), n);
  demo.position = Eigen::Map<const Eigen::MatrixXd>(values.data(), D, n);
  return demo;
}

Demo readDemoCsv(const std::string& path) { return parseDemoCsv(common::readTextFile(path), path); }

std::string formatDemoCsv(const Demo& demo) {
  std::ostringstream out;
  out << std::setprecision(17) << "t";
  for (const auto& name : demo.columns) out << ',' << name;
  out << '\n';
  for (Eigen::Index i = 0; i < demo.t_s.size(); ++i) {
    out << demo.t_s(i);
    for (Eigen::Index r = 0; r < demo.position.rows(); ++r) out << ',' << demo.position(r, i);
    out << '\n';
  }
  return out.str();
}

}  // namespace dmp
