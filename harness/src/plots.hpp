#pragma once
// `harness plot`: gnuplot PNGs of a peg-ring result directory, under DIR/plots/:
//   learning_curve.png   mean attempts per insertion, 95 % band across seeds, per group, with Table II
//   initial_offsets.png  start points and calibration probes relative to the true centre (paper Fig. 12)
//   attempt_paths.png    the attempts of a few trials, relative to the true centre (paper Fig. 11)
// The data (.dat) and the gnuplot script stay beside the PNGs, so a figure can be restyled by hand.
#include <string>
#include <vector>

namespace harness {

/// Writes the plots; returns the PNG paths. Throws common::InputError for a directory that is not a
/// result, std::runtime_error if gnuplot fails.
std::vector<std::string> plotResultDir(const std::string& dir);

}  // namespace harness
