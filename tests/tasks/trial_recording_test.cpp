// The trial recording file: frames and contacts round-trip exactly (float32), the rate rule, selections,
// and damaged files as InputErrors.
#include <catch2/catch.hpp>

#include "common/input_error.hpp"
#include "tasks/recording/record_selection.hpp"
#include "tasks/recording/trial_recording.hpp"

TEST_CASE("a recording round-trips its frames and contacts, frame k due at k / rate") {
  tasks::TrialRecorder rec(100, {{"pose:peg", 7}, {"force", 3}}, 0.05);
  CHECK(rec.stride() == 2 + 7 + 3);
  CHECK(rec.offset("force") == 9);
  CHECK_THROWS_AS(rec.offset("nothing"), std::out_of_range);
  int frames = 0;
  for (int step = 1; step <= 1000; ++step) {  // 1 s at 1 kHz, more frames than reserved
    const double t = 0.001 * step;
    if (!rec.due(t)) continue;
    float* f = rec.addFrame(t);
    for (int i = 0; i < 10; ++i) f[2 + i] = static_cast<float>(step * 10 + i);
    for (int c = 0; c < frames % 3; ++c) {
      const double p[3] = {t, 1.0 * c, -1.0}, force[3] = {0, 0, 0.5 * c};
      rec.addContact(p, force);
    }
    ++frames;
  }
  CHECK(frames == 101);  // t = 0.001 (the first step), then 0.01, 0.02, ..., 1.0
  const auto back = tasks::decodeTrialRecording(rec.encode({{"task", "test"}}), "mem");
  CHECK(back.header.at("task") == "test");
  CHECK(back.frame_count == 101);
  REQUIRE(back.frames.size() == 101 * 12);
  std::size_t contacts = 0;
  for (std::size_t k = 0; k < back.frame_count; ++k) {
    const int step = k == 0 ? 1 : static_cast<int>(10 * k);
    CHECK(back.frames[k * 12] == static_cast<float>(0.001 * step));
    CHECK(back.frames[k * 12 + 1] == static_cast<float>(k % 3));
    CHECK(back.frames[k * 12 + 2 + 9] == static_cast<float>(step * 10 + 9));
    for (std::size_t c = 0; c < k % 3; ++c, ++contacts) CHECK(back.contacts[6 * contacts + 5] == static_cast<float>(0.5 * c));
  }
  CHECK(back.contacts.size() == 6 * contacts);
  rec.reset();
  CHECK(rec.frameCount() == 0);
  CHECK(rec.due(0.0));
}

TEST_CASE("damaged recordings are InputErrors") {
  tasks::TrialRecorder rec(50, {{"x", 2}});
  float* f = rec.addFrame(0.0);
  f[2] = 1;
  const std::string good = rec.encode(common::Json::object());
  REQUIRE_NOTHROW(tasks::decodeTrialRecording(good, "good"));
  std::string wrong_kind = good;
  wrong_kind.replace(wrong_kind.find("trial_recording"), 15, "trial_recordinX");
  for (const std::string& bad : {std::string(), std::string("SKREC01\n"), good.substr(0, good.size() - 4), good + "abcd",
                                 "SKREC02\n" + good.substr(8), wrong_kind,
                                 std::string("SKREC01\n\xff\xff\xff\x7f", 12)}) {
    CHECK_THROWS_AS(tasks::decodeTrialRecording(bad, "bad.rec"), common::InputError);
  }
}

TEST_CASE("record selections: none, all, failed, first:N, seed:insertion") {
  using tasks::parseRecordSelection;
  CHECK(parseRecordSelection("none").off());
  CHECK(parseRecordSelection("all").keeps(7, 99, true));
  const auto failed = parseRecordSelection("failed");
  CHECK(failed.captures(1, 0));
  CHECK(!failed.keeps(1, 0, true));
  CHECK(failed.keeps(1, 0, false));
  const auto first = parseRecordSelection("first:2");
  CHECK(first.keeps(5, 1, true));
  CHECK(!first.captures(5, 2));
  const auto ids = parseRecordSelection("3:0,12:7");
  CHECK(ids.keeps(3, 0, true));
  CHECK(ids.keeps(12, 7, false));
  CHECK(!ids.captures(3, 7));
  CHECK(!ids.captures(12, 0));
  for (const char* s : {"none", "all", "failed", "first:3", "3:0,12:7"}) CHECK(tasks::toString(parseRecordSelection(s)) == s);
  for (const char* s : {"", "first", "first:", "first:-1", "ALL", "1:2:3", "1;2", "x:1"})
    CHECK_THROWS_AS(parseRecordSelection(s), common::InputError);
}
