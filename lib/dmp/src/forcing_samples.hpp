#pragma once
// The regression data shared by all fitting methods: per sample of every demo its phase, active basis
// window, normalized activations, forcing target and the variant transform of its demo.
#include <Eigen/Core>
#include <vector>

#include "dmp/basis.hpp"
#include "dmp/demo.hpp"
#include "dmp/skill_spec.hpp"

namespace dmp::detail {

struct ForcingSample {
  int demo = 0;
  double s = 0;
  BasisWindow window;
  int phi_offset = 0;       // into ForcingData::phi
};

struct ForcingData {
  std::vector<ForcingSample> samples;
  std::vector<double> phi;               // flattened windows
  Eigen::MatrixXd targets;               // f_i(t), D x samples (column k: samples[k])
  std::vector<Eigen::MatrixXd> transforms;  // M_i per demo
  int dimension = 0;
};

ForcingData buildForcingData(const SkillSpec& spec, const std::vector<PreparedDemo>& demos,
                             const std::vector<Eigen::MatrixXd>& transforms);

/// Weights of the closed-form locally weighted regression (D x N).
Eigen::MatrixXd fitLwr(const SkillSpec& spec, const ForcingData& data);

/// Ceres least squares of the forcing term; starts from and overwrites `weights`.
SolverReport fitCeresForcing(const ForcingData& data, double regularization, double huber_delta, int max_iterations,
                             Eigen::MatrixXd& weights);

/// Ceres least squares of the integrated rollout's positions; starts from and overwrites `weights`.
SolverReport fitCeresTrajectory(const SkillSpec& spec, const std::vector<PreparedDemo>& demos,
                                const std::vector<Eigen::MatrixXd>& transforms, double regularization,
                                int max_iterations, double integration_dt_s, Eigen::MatrixXd& weights);

}  // namespace dmp::detail
