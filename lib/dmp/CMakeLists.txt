# skill::dmp — dynamic movement primitives (paper eq. 1–13), fitting (LWR, Ceres), skill files.
skill_add_library(NAME dmp DEPS skill::common Eigen3::Eigen PRIVATE_DEPS Ceres::ceres)
