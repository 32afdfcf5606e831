#include "tasks/recording/trial_recording.hpp"

#include <cstring>
#include <stdexcept>

#include "common/binary_file.hpp"

namespace tasks {
namespace {

constexpr char kMagic[] = "SKREC01\n";
constexpr std::size_t kMagicSize = 8, kPrefix = 12, kContactFloats = 6;

void appendFloats(std::string& out, const std::vector<float>& v) {
  static_assert(sizeof(float) == 4, "float32 expected");
  const std::size_t at = out.size();
  out.resize(at + 4 * v.size());
  std::memcpy(&out[at], v.data(), 4 * v.size());  // the machines we build for are little-endian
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
  header["version"] = 1;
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
  appendFloats(out, frames_);
  appendFloats(out, contacts_);
  return out;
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
    if (rec.header.at("version") != 1) throw fail("version", "unknown version (this harness reads 1)");
    for (const auto& c : rec.header.at("channels")) {
      const int size = c.at("size").get<int>();
      if (size < 1) throw fail("channels", "a channel of size < 1");
      rec.stride += size;
    }
    rec.frame_count = rec.header.at("frame_count").get<std::size_t>();
    const auto contact_count = rec.header.at("contact_count").get<std::size_t>();
    const std::size_t frame_floats = rec.frame_count * static_cast<std::size_t>(rec.stride);
    if ((bytes.size() - kPrefix - h) != 4 * (frame_floats + kContactFloats * contact_count))
      throw fail("frame_count", "the file's size does not match frame_count and contact_count");
    rec.frames.resize(frame_floats);
    rec.contacts.resize(kContactFloats * contact_count);
    std::memcpy(rec.frames.data(), bytes.data() + kPrefix + h, 4 * frame_floats);
    std::memcpy(rec.contacts.data(), bytes.data() + kPrefix + h + 4 * frame_floats, 4 * rec.contacts.size());
  } catch (const common::Json::exception& e) {
    throw fail("", std::string("malformed header: ") + e.what());
  }
  return rec;
}

TrialRecording readTrialRecording(const std::string& path) {
  return decodeTrialRecording(common::readBinaryFile(path), path);
}

}  // namespace tasks
