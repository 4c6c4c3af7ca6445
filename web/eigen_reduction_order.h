#pragma once
// Included before every file of the browser build (cmake/web_dependencies.cmake).
//
// On x86-64 Eigen sums a 3-vector (dot, squaredNorm, a row of a 3 x 3 product)
// with SSE2 as (x + y) + z; without SIMD support, as on WebAssembly, it splits
// the terms in halves, x + (y + z), which rounds differently. This sums three
// terms left to right as the native build does, so the browser's core gives
// the native core's bits.
#include <Eigen/Core>

namespace Eigen {
namespace internal {

template <typename Func, typename Evaluator, int Start>
struct redux_novec_unroller<Func, Evaluator, Start, 3> {
  typedef typename Evaluator::Scalar Scalar;
  static EIGEN_STRONG_INLINE Scalar run(const Evaluator& eval, const Func& func) {
    return func(func(redux_novec_unroller<Func, Evaluator, Start, 1>::run(eval, func),
                     redux_novec_unroller<Func, Evaluator, Start + 1, 1>::run(eval, func)),
                redux_novec_unroller<Func, Evaluator, Start + 2, 1>::run(eval, func));
  }
};

}  // namespace internal
}  // namespace Eigen
