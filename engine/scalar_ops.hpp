#pragma once
// The scalar twin of the SIMD layer: the handful of Highway operations the force evaluators use, for double
// (and float).
// An evaluator written against these names compiles unchanged for double and for a Highway vector
// (whose operations are found by argument-dependent lookup), and both perform the same IEEE operations
// in the same order, so the scalar reference and every SIMD width give the same bits.
#include <cmath>

namespace gd {

inline double Sqrt(double v) { return std::sqrt(v); }
inline double Max(double a, double b) { return a > b ? a : b; }
inline double Min(double a, double b) { return a < b ? a : b; }
inline double Abs(double v) { return std::fabs(v); }
inline double Neg(double v) { return -v; }
inline double CopySign(double magnitude, double sign) { return std::copysign(magnitude, sign); }
inline double IfThenElse(bool m, double yes, double no) { return m ? yes : no; }
inline double IfThenElseZero(bool m, double yes) { return m ? yes : 0.0; }
inline bool And(bool a, bool b) { return a && b; }
// The same for float (Precision::Float's reference).
inline float Sqrt(float v) { return std::sqrt(v); }
inline float Max(float a, float b) { return a > b ? a : b; }
inline float Min(float a, float b) { return a < b ? a : b; }
inline float Abs(float v) { return std::fabs(v); }
inline float Neg(float v) { return -v; }
inline float CopySign(float magnitude, float sign) { return std::copysign(magnitude, sign); }
inline float IfThenElseZero(bool m, float yes) { return m ? yes : 0.0f; }

}  // namespace gd
