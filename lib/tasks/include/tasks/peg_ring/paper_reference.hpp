#pragma once
// The paper's Table II (Dong, Si, Yang: average attempts to a successful insertion after n insertions).
#include <array>

namespace tasks::peg_ring {

inline constexpr std::array<int, 6> kPaperCheckpoints{0, 5, 10, 20, 50, 100};
inline constexpr std::array<double, 6> kPaperMeanAttempts{11.7, 8.3, 5.4, 3.4, 2.3, 2.1};

}  // namespace tasks::peg_ring
