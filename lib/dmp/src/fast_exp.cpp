#include "fast_exp.hpp"

namespace dmp::detail {

DMP_SIMD_CLONES void expBatch(double* x, int n) { fastExpBatch(x, n); }

}  // namespace dmp::detail
