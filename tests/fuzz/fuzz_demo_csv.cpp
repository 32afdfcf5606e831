// The demonstration CSV reader, then what `harness fit --method lwr` does with a demo it accepts (smoothing,
// the forcing targets, the LWR weights, the fit report's rollout): an accepted demo gives a finite skill.
#include "dmp/demo.hpp"
#include "dmp/fit.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::acceptsOrRejects([&] {
    const dmp::Demo demo = dmp::parseDemoCsv(fuzz::text(data, size), "fuzz.csv");
    dmp::FitOptions options;
    options.method = dmp::FitMethod::lwr;
    options.basis_count = 5;
    const dmp::SkillSpec skill = dmp::fitSkill({demo}, options);
    fuzz::check(skill.weights.allFinite(), "fitSkill returned non-finite weights without an error");
  });
  return 0;
}
