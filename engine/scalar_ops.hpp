#pragma once
// The scalar twin of the SIMD layer: the handful of Highway operations the force evaluators use, for double
// (and float, Precision::Float's reference).
// An evaluator written against these names compiles unchanged for double and for a Highway vector
// (whose operations are found by argument-dependent lookup), and both perform the same IEEE operations
// in the same order, so the scalar reference and every SIMD width give the same bits.
#include <cmath>
#include <concepts>

namespace gd {

template <std::floating_point R>
inline R Sqrt(R v) { return std::sqrt(v); }
template <std::floating_point R>
inline R Max(R a, R b) { return a > b ? a : b; }
template <std::floating_point R>
inline R Min(R a, R b) { return a < b ? a : b; }
template <std::floating_point R>
inline R Abs(R v) { return std::fabs(v); }
template <std::floating_point R>
inline R CopySign(R magnitude, R sign) { return std::copysign(magnitude, sign); }
template <std::floating_point R>
inline R IfThenElseZero(bool m, R yes) { return m ? yes : R{0}; }
template <std::floating_point R>
inline R Fma(R a, R b, R c) { return std::fma(a, b, c); }
template <std::floating_point R>
inline R Fnma(R a, R b, R c) { return std::fma(-a, b, c); }

}  // namespace gd
