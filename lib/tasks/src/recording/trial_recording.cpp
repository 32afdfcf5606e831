#include "tasks/recording/trial_recording.hpp"

#include <zlib.h>

#include <cstring>
#include <stdexcept>

#include "common/binary_file.hpp"

namespace tasks {
namespace {

constexpr char kMagic[] = "SKREC01\n";
constexpr std::size_t kMagicSize = 8, kPrefix = 12, kContactFloats = 6;

// The payload is the frames, then the contacts, each float32 array stored column by column and byte plane
// by byte plane (all first bytes of a column, then all second bytes, ...) and deflated with zlib. A column
// changes slowly from frame to frame, so its high bytes repeat: 364 kB of a 20-attempt insertion become
// 190 kB (deflate alone: 262 kB). Lossless.
void appendShuffled(std::string& out, const std::vector<float>& v, std::size_t columns) {
  static_assert(sizeof(float) == 4, "float32 expected");
  const std::size_t rows = columns ? v.size() / columns : 0;
  const auto* bytes = reinterpret_cast<const unsigned char*>(v.data());  // little-endian machines only
  for (std::size_t b = 0; b < 4; ++b)
    for (std::size_t c = 0; c < columns; ++c)
      for (std::size_t r = 0; r < rows; ++r) out += static_cast<char>(bytes[4 * (r * columns + c) + b]);
}

void readShuffled(const unsigned char* in, std::vector<float>& v, std::size_t columns) {
  const std::size_t rows = columns ? v.size() / columns : 0;
  auto* bytes = reinterpret_cast<unsigned char*>(v.data());
  for (std::size_t b = 0; b < 4; ++b)
    for (std::size_t c = 0; c < columns; ++c)
      for (std::size_t r = 0; r < rows; ++r) bytes[4 * (r * columns + c) + b] = *in++;
}

}  // namespace

TrialRecorder::TrialRecorder(double rate_hz, const std::vector<RecordChannel>& channels, double reserve_s)
    : rate_hz_(rate_hz) {
  if (!(rate_hz > 0)) throw std::invalid_argument("TrialRecorder: the rate must be positive");
  channels_ = {{"t_s", 1}, {"contacts", 1}};
  channels_.insert(channels_.end(), channels.begin(), channels.end());
  for (const auto& c : channels_) stride_ += c.size;
  const auto frames = static_cast<std::size_t>(reserve_s * rate_hz) + 1;
  frames_.reserve(frames * static_cast<std::size_t>(stride_));
  contacts_.reserve(frames * 8 * kContactFloats);
}

void TrialRecorder::reset() {
  frame_count_ = 0;
  frames_.clear();
  contacts_.clear();
}

float* TrialRecorder::addFrame(double t_s) {
  frames_.resize(frames_.size() + static_cast<std::size_t>(stride_), 0.0f);
  float* frame = frames_.data() + frame_count_ * static_cast<std::size_t>(stride_);
  frame[0] = static_cast<float>(t_s);
  ++frame_count_;
  return frame;
}

void TrialRecorder::addContact(const double point_m[3], const double force_n[3]) {
  for (int i = 0; i < 3; ++i) contacts_.push_back(static_cast<float>(point_m[i]));
  for (int i = 0; i < 3; ++i) contacts_.push_back(static_cast<float>(force_n[i]));
  frames_[(frame_count_ - 1) * static_cast<std::size_t>(stride_) + 1] += 1.0f;
}

int TrialRecorder::offset(const std::string& channel) const {
  int at = 0;
  for (const auto& c : channels_) {
    if (c.name == channel) return at;
    at += c.size;
  }
  throw std::out_of_range("TrialRecorder: no channel '" + channel + "'");
}

std::string TrialRecorder::encode(common::Json header) const {
  header["kind"] = "trial_recording";
  header["version"] = 2;
  header["rate_hz"] = rate_hz_;
  header["frame_count"] = frame_count_;
  header["contact_count"] = contacts_.size() / kContactFloats;
  common::Json channels = common::Json::array();
  for (const auto& c : channels_) channels.push_back({{"name", c.name}, {"size", c.size}});
  header["channels"] = channels;
  std::string json = header.dump();
  json.append((4 - (kPrefix + json.size()) % 4) % 4, ' ');
  std::string out(kMagic, kMagicSize);
  const auto h = static_cast<std::uint32_t>(json.size());
  for (int i = 0; i < 4; ++i) out += static_cast<char>((h >> (8 * i)) & 0xFF);
  out += json;
  std::string raw;
  raw.reserve(4 * (frames_.size() + contacts_.size()));
  appendShuffled(raw, frames_, static_cast<std::size_t>(stride_));
  appendShuffled(raw, contacts_, kContactFloats);
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string packed(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(&packed[0]), &size, reinterpret_cast<const Bytef*>(raw.data()),
                static_cast<uLong>(raw.size()), 6) != Z_OK)
    throw std::runtime_error("TrialRecorder: zlib could not compress the frames");
  packed.resize(size);
  return out + packed;
}

int TrialRecording::offset(const std::string& channel) const {
  int at = 0;
  for (const auto& c : header.at("channels")) {
    if (c.at("name").get<std::string>() == channel) return at;
    at += c.at("size").get<int>();
  }
  throw common::InputError({source, 0, 0, "channels"}, "the recording has no channel '" + channel + "'");
}

TrialRecording decodeTrialRecording(const std::string& bytes, const std::string& source) {
  const auto fail = [&](const std::string& key, const std::string& msg) {
    return common::InputError({source, 0, 0, key}, msg);
  };
  if (bytes.size() < kPrefix || bytes.compare(0, kMagicSize, kMagic) != 0)
    throw fail("", "not a trial recording (no SKREC01 header)");
  std::uint32_t h = 0;
  for (int i = 0; i < 4; ++i) h |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[kMagicSize + i])) << (8 * i);
  if (h > bytes.size() - kPrefix || (kPrefix + h) % 4 != 0) throw fail("", "the header size does not fit the file");
  TrialRecording rec;
  rec.source = source;
  rec.header = common::Json::parse(bytes.substr(kPrefix, h), nullptr, false);
  if (rec.header.is_discarded() || !rec.header.is_object()) throw fail("", "the header is not a JSON object");
  try {
    if (rec.header.at("kind") != "trial_recording") throw fail("kind", "expected \"trial_recording\"");
    if (rec.header.at("version") != 2) throw fail("version", "unknown version (this harness reads 2)");
    for (const auto& c : rec.header.at("channels")) {
      const int size = c.at("size").get<int>();
      if (size < 1) throw fail("channels", "a channel of size < 1");
      rec.stride += size;
    }
    rec.frame_count = rec.header.at("frame_count").get<std::size_t>();
    const auto contact_count = rec.header.at("contact_count").get<std::size_t>();
    const std::size_t frame_floats = rec.frame_count * static_cast<std::size_t>(rec.stride);
    if (frame_floats > (std::size_t{1} << 32) || contact_count > (std::size_t{1} << 30))
      throw fail("frame_count", "frame_count or contact_count too large");
    rec.frames.resize(frame_floats);
    rec.contacts.resize(kContactFloats * contact_count);
    const std::size_t raw_size = 4 * (rec.frames.size() + rec.contacts.size());
    std::string raw(raw_size, '\0');
    uLongf size = static_cast<uLongf>(raw_size);
    uLong packed = static_cast<uLong>(bytes.size() - kPrefix - h);
    if (uncompress2(reinterpret_cast<Bytef*>(&raw[0]), &size, reinterpret_cast<const Bytef*>(bytes.data() + kPrefix + h),
                    &packed) != Z_OK ||
        size != raw_size || packed != bytes.size() - kPrefix - h)
      throw fail("frame_count", "the frames do not inflate to frame_count and contact_count");
    const auto* in = reinterpret_cast<const unsigned char*>(raw.data());
    readShuffled(in, rec.frames, static_cast<std::size_t>(rec.stride));
    readShuffled(in + 4 * rec.frames.size(), rec.contacts, kContactFloats);
  } catch (const common::Json::exception& e) {
    throw fail("", "malformed header: " + common::describeJsonShapeError(e));
  }
  return rec;
}

TrialRecording readTrialRecording(const std::string& path) {
  return decodeTrialRecording(common::readBinaryFile(path), path);
}

}  // namespace tasks
