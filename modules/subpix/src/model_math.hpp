// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Elementary functions for the model's formulas, for T = double (reference path); the overloads
// for T = FloatChunk (16 floats, the fit's inner loop) are in float_chunk.hpp.
#ifndef OPENCV_SUBPIX_MODEL_MATH_HPP
#define OPENCV_SUBPIX_MODEL_MATH_HPP

#include <algorithm>
#include <cmath>

//! the model's formulas are inlined into the kernels' loops (one call per chunk of pixels otherwise)
#if defined(__GNUC__) || defined(__clang__)
#  define SUBPIX_INLINE inline __attribute__((always_inline))
#else
#  define SUBPIX_INLINE inline
#endif
#if defined(__GNUC__) || defined(__clang__)
#  define SUBPIX_NOINLINE __attribute__((noinline))
#elif defined(_MSC_VER)
#  define SUBPIX_NOINLINE __declspec(noinline)
#else
#  define SUBPIX_NOINLINE
#endif

namespace cv { namespace subpix {

//! the scalar type of T (float for a FloatChunk)
template<typename T> struct MathScalar { typedef T type; };

inline double mathExp(double x) { return std::exp(x); }
inline double mathAbs(double x) { return std::abs(x); }
inline double mathSqrt(double x) { return std::sqrt(x); }
inline double mathTanh(double x) { return std::tanh(x); }
inline double mathMax(double x, double s) { return std::max(x, s); }
//! x >= 0 ? a : b
inline double mathSelectNonNeg(double x, double a, double b) { return x >= 0 ? a : b; }
//! x > 0 ? a : b
inline double mathSelectPositive(double x, double a, double b) { return x > 0 ? a : b; }

/** Standard normal CDF and density with one exponential: Abramowitz & Stegun 7.1.26 for erf
(absolute error below 1.5e-7, i.e. 3e-7 of the corner's contrast), sharing exp(-x^2/2) with the
density. The tests hold it against the libm erfc. */
template<typename T> SUBPIX_INLINE T mathCdfPdf(const T& x, T& pdf)
{
    typedef typename MathScalar<T>::type S;
    const T e = mathExp(T(S(-0.5) * x * x));
    pdf = S(0.39894228040143267794) * e;
    const T t = S(1) / (S(1) + S(0.3275911 * 0.70710678118654752440) * mathAbs(x));
    const T tail = S(0.5) * e * t * (S(0.254829592) + t * (S(-0.284496736) + t * (S(1.421413741) +
                   t * (S(-1.453152027) + t * S(1.061405429)))));  // Phi(-|x|)
    return mathSelectNonNeg(x, T(S(1) - tail), tail);
}

}} // namespace cv::subpix

#endif
