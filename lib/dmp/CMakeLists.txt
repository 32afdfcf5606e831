# skill::dmp — dynamic movement primitives (paper eq. 1–13), fitting (LWR, Ceres), skill files.
skill_add_library(NAME dmp DEPS skill::common Eigen3::Eigen PRIVATE_DEPS Ceres::ceres)

# The documented generator of the synthetic demos in experiments/demos/ (run by scripts/make-demos).
add_executable(dmp_make_demos tools/make_demos.cpp)
target_link_libraries(dmp_make_demos PRIVATE skill::dmp)
skill_set_warnings(dmp_make_demos)

# -fno-trapping-math lets GCC vectorize the branch-free clamp in the batched exp of the forcing term
# (fast_exp.hpp); it changes no result, it only drops the assumption that floating-point operations may
# trap. -ffp-contract=off: no fused multiply-adds in the clones that could use them, so every clone
# rounds alike and rollouts are bit-identical on every x86-64 CPU. -Wno-psabi: the 4-double vector
# helpers (src/simd.hpp) are always inlined, so GCC's note about passing them by value does not apply.
target_compile_options(skill_dmp PRIVATE -ffp-contract=off -Wno-psabi $<$<CXX_COMPILER_ID:GNU>:-fno-trapping-math>)
