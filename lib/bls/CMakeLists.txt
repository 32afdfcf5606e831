# skill::bls — Broad Learning System with exact incremental learning (paper eq. 14–20).
skill_add_library(NAME bls DEPS skill::common Eigen3::Eigen)
