#pragma once
// Trial recordings (`harness run --record`): frames of one trial sampled at a fixed rate from the run's own
// clock, written as one compact file (".rec") that `harness view` turns into a replay page.
//
// File layout (little-endian):
//   "SKREC01\n"          8 bytes
//   header size H         uint32; 12 + H is a multiple of 4 (the JSON is padded with spaces)
//   header                H bytes of JSON: {"kind":"trial_recording","version":2,"rate_hz",
//                         "frame_count","contact_count","channels":[{"name","size"}...], ...the task's keys}
//   payload               zlib (deflate) of: frames, then contacts, each stored column by column and byte
//                         plane by byte plane (for each of the float's 4 bytes, low first: that byte of
//                         column 0 in every row, then of column 1, ...):
//     frames              float32[frame_count][stride], stride = sum of the channel sizes; channel 0 is
//                         "t_s" (trial time), channel 1 "contacts" (how many contact records the frame has)
//     contacts            float32[contact_count][6]: point (m) and force (N), world frame, frame by frame
#include <cstdint>
#include <string>
#include <vector>

#include "common/json_file.hpp"

namespace tasks {

/// Frames per second of simulation time of every `--record`ed trial.
constexpr double kDefaultRecordRateHz = 100;

struct RecordChannel {
  std::string name;
  int size = 1;
};

/// Collects the frames of one trial. Off (no recorder) costs the caller one pointer test per step; on, a
/// frame is taken when due(t) says so, into storage reserved ahead (no allocation in the common case).
class TrialRecorder {
 public:
  /// `channels` follow the two that every recording has ("t_s", "contacts").
  TrialRecorder(double rate_hz, const std::vector<RecordChannel>& channels, double reserve_s = 10);

  void reset();
  double rateHz() const noexcept { return rate_hz_; }
  /// True when the next frame is due at trial time t_s (frame k is due at k / rate_hz).
  bool due(double t_s) const noexcept { return t_s >= static_cast<double>(frame_count_) / rate_hz_ - 1e-9; }
  /// Starts a frame at t_s and returns its values (stride() floats, "t_s" set, "contacts" 0).
  float* addFrame(double t_s);
  /// Adds a contact record to the frame just started.
  void addContact(const double point_m[3], const double force_n[3]);
  /// Offset of a channel in a frame; throws std::out_of_range for an unknown name.
  int offset(const std::string& channel) const;
  int stride() const noexcept { return stride_; }
  std::size_t frameCount() const noexcept { return frame_count_; }

  /// The file's bytes, with `header` (an object: the task's keys) completed by the layout keys.
  std::string encode(common::Json header) const;

 private:
  double rate_hz_;
  std::vector<RecordChannel> channels_;
  int stride_ = 0;
  std::size_t frame_count_ = 0;
  std::vector<float> frames_;
  std::vector<float> contacts_;
};

/// A recording read back: the header and the two float arrays.
struct TrialRecording {
  common::Json header;
  int stride = 0;
  std::size_t frame_count = 0;
  std::vector<float> frames;
  std::vector<float> contacts;
  /// Offset of a channel in a frame; throws common::InputError (naming `source`) for an unknown name.
  int offset(const std::string& channel) const;
  std::string source;
};

/// Throws common::InputError naming the file and what is wrong (magic, sizes, header keys).
TrialRecording readTrialRecording(const std::string& path);
TrialRecording decodeTrialRecording(const std::string& bytes, const std::string& source);

}  // namespace tasks
