#pragma once
// Reports of a peg-ring result directory beyond its table (summary.hpp): `harness compare` and `harness plot`.
//
// plotResult writes gnuplot PNGs under DIR/plots/:
//   learning_curve.png   mean attempts per insertion, 95 % band across seeds, per group, with Table II
//   per_seed.png         every seed's own curve (sliding mean over the table window), a colour per group
//   initial_offsets.png  start points and calibration probes relative to the true centre (paper Fig. 12)
//   attempt_paths.png    the attempts of a few trials, relative to the true centre (paper Fig. 11)
// The data (.dat) and the gnuplot script stay beside the PNGs, so a figure can be restyled by hand.
#include <string>
#include <vector>

#include "common/json_file.hpp"

namespace tasks::peg_ring {

/// The attempt tables of several result directories side by side, with the difference of each group to
/// the same-named group of the first directory (or its first group) and Welch's 95 % interval over seeds.
std::string compareMarkdown(const std::vector<std::string>& dirs, const std::vector<common::Json>& summaries);

/// Writes the plots of the result in `dir` (its summary given); returns the PNG paths. Throws
/// std::runtime_error if gnuplot fails.
std::vector<std::string> plotResult(const std::string& dir, const common::Json& summary);

}  // namespace tasks::peg_ring
