#include "common/binary_file.hpp"

#include <fstream>
#include <iterator>

#include "common/input_error.hpp"
#include "common/path_probe.hpp"

namespace common {

std::string readBinaryFile(const std::string& path) {
  if (isDirectory(path)) throw InputError({path, 0, 0, ""}, "is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0, ""}, "cannot open file");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace common
