// Skill files (kind "skill"), then a rollout of every skill the reader accepts, as `harness rollout` does;
// an accepted rollout is finite. Rollouts over 20000 steps are not run (the library bounds them at a
// million steps with an InputError; a fuzzer input must stay fast).
#include <algorithm>
#include <cmath>

#include "common/json_file.hpp"
#include "dmp/rollout.hpp"
#include "dmp/skill_file.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::acceptsOrRejects([&] {
    const dmp::SkillSpec skill =
        dmp::skillFromJson(common::parseJsonText(fuzz::text(data, size), "fuzz.json"), "fuzz.json");
    dmp::RolloutOptions options;
    options.dt_s = std::min(options.dt_s, 0.5 * dmp::maxStableStep_s(skill.k, skill.d, skill.tau_s, options.integrator));
    if (!(std::ceil(skill.tau_s / options.dt_s) <= 20000)) return;
    const dmp::Trajectory t = dmp::rolloutTrajectory(skill, options);
    fuzz::check(t.position.allFinite() && t.velocity.allFinite(), "rollout returned non-finite samples without an error");
  });
  return 0;
}
