#pragma once
#include <string>

namespace tasks::peg_ring {

/// Checks an experiment file and everything it names: the experiment document, its world (lib/sim),
/// its skills (lib/dmp), its tree against the node registry (lib/bt), and every sweep point.
/// Throws common::InputError naming the file and key of the first problem.
void validateExperiment(const std::string& path);

}  // namespace tasks::peg_ring
