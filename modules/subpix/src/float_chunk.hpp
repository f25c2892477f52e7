// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// FloatChunk: 16 floats processed together, the type the model's formulas are evaluated on in the
// fit's inner loop. It lives in the namespace SUBPIX_SIMD_NS, one per instruction set the kernel is
// compiled for (model_kernel*.cpp), so that no function compiled for one instruction set is shared
// with another through the linker. With GCC/Clang it is a generic vector that the compiler maps to
// the target (4 SSE, 2 AVX or 1 AVX-512 registers: the independent parts hide the latency of the
// formulas' long chains; 16 against 8 and 32: doc/results/thresholds.md); elsewhere a plain array the
// compiler may vectorise.
#ifndef OPENCV_SUBPIX_FLOAT_CHUNK_HPP
#define OPENCV_SUBPIX_FLOAT_CHUNK_HPP
#ifndef SUBPIX_SIMD_NS
#error "define SUBPIX_SIMD_NS (the instruction set's namespace) before including float_chunk.hpp"
#endif

#include <cmath>
#include <cstring>
#include <cstdint>
#include "model_math.hpp"
#if defined(__GNUC__) && defined(__SSE2__)
#  include <immintrin.h>
#endif

namespace cv { namespace subpix { namespace SUBPIX_SIMD_NS {

// (a build may ask for another width; the fuzz targets' sanitizer build asks for 16 whatever the
// default: with clang's ASan/UBSan 32 floats compile for tens of minutes)
#ifndef SUBPIX_CHUNK_FLOATS
#  define SUBPIX_CHUNK_FLOATS 16
#endif
static const int kChunk = SUBPIX_CHUNK_FLOATS;  // (see above)

#define SUBPIX_CHUNK_INLINE SUBPIX_INLINE
#if defined(__GNUC__) || defined(__clang__)
#  define SUBPIX_CHUNK_VECTOR 1
// the widest native vector of the target: the chunk is kParts of them
#  if defined(__AVX512F__)
static const int kVecBytes = 64;
#  elif defined(__AVX__)
static const int kVecBytes = 32;
#  else
static const int kVecBytes = 16;
#  endif
typedef float VecF __attribute__((vector_size(kVecBytes)));
typedef int32_t VecI __attribute__((vector_size(kVecBytes)));
static const int kLanes = kVecBytes / 4, kParts = kChunk / kLanes;
#  define SUBPIX_PARTS(stmt) for (int p_ = 0; p_ < kParts; p_++) { stmt; }
#endif

struct FloatChunk
{
#ifdef SUBPIX_CHUNK_VECTOR
    VecF v[kParts];
    SUBPIX_CHUNK_INLINE FloatChunk() { SUBPIX_PARTS(v[p_] = VecF{}) }
    SUBPIX_CHUNK_INLINE FloatChunk(float s) { SUBPIX_PARTS(v[p_] = VecF{} + s) }
    // lanes through the element type (GCC and Clang allow a vector to be accessed as its elements)
    SUBPIX_CHUNK_INLINE float& operator[](int i) { return reinterpret_cast<float*>(v)[i]; }
    SUBPIX_CHUNK_INLINE float operator[](int i) const { return reinterpret_cast<const float*>(v)[i]; }
#else
    float v[kChunk];
    SUBPIX_CHUNK_INLINE FloatChunk() { for (int i = 0; i < kChunk; i++) v[i] = 0.f; }
    SUBPIX_CHUNK_INLINE FloatChunk(float s) { for (int i = 0; i < kChunk; i++) v[i] = s; }
    SUBPIX_CHUNK_INLINE float& operator[](int i) { return v[i]; }
    SUBPIX_CHUNK_INLINE float operator[](int i) const { return v[i]; }
#endif
    static SUBPIX_CHUNK_INLINE FloatChunk Zero() { return FloatChunk(0.f); }
    SUBPIX_CHUNK_INLINE FloatChunk& operator+=(const FloatChunk& b);
    SUBPIX_CHUNK_INLINE FloatChunk abs() const;
    SUBPIX_CHUNK_INLINE FloatChunk sign() const;
};

//! per-lane comparison result: all bits set where true
struct ChunkMask
{
#ifdef SUBPIX_CHUNK_VECTOR
    VecI m[kParts];
#else
    int32_t m[kChunk];
#endif
    //! this ? a : b, per lane
    SUBPIX_CHUNK_INLINE FloatChunk select(const FloatChunk& a, const FloatChunk& b) const;
    //! true in some lane
    SUBPIX_CHUNK_INLINE bool any() const;
};

#ifdef SUBPIX_CHUNK_VECTOR
#  define SUBPIX_BINOP(op) \
    SUBPIX_CHUNK_INLINE FloatChunk operator op(const FloatChunk& a, const FloatChunk& b) { FloatChunk r; SUBPIX_PARTS(r.v[p_] = a.v[p_] op b.v[p_]) return r; } \
    SUBPIX_CHUNK_INLINE FloatChunk operator op(const FloatChunk& a, float b) { FloatChunk r; SUBPIX_PARTS(r.v[p_] = a.v[p_] op b) return r; } \
    SUBPIX_CHUNK_INLINE FloatChunk operator op(float a, const FloatChunk& b) { FloatChunk r; SUBPIX_PARTS(r.v[p_] = a op b.v[p_]) return r; }
#  define SUBPIX_CMPOP(op) \
    SUBPIX_CHUNK_INLINE ChunkMask operator op(const FloatChunk& a, const FloatChunk& b) { ChunkMask r; SUBPIX_PARTS(r.m[p_] = (VecI)(a.v[p_] op b.v[p_])) return r; } \
    SUBPIX_CHUNK_INLINE ChunkMask operator op(const FloatChunk& a, float b) { ChunkMask r; SUBPIX_PARTS(r.m[p_] = (VecI)(a.v[p_] op b)) return r; }
SUBPIX_CHUNK_INLINE FloatChunk operator-(const FloatChunk& a) { FloatChunk r; SUBPIX_PARTS(r.v[p_] = -a.v[p_]) return r; }
SUBPIX_CHUNK_INLINE FloatChunk ChunkMask::select(const FloatChunk& a, const FloatChunk& b) const
{
    FloatChunk r;
    SUBPIX_PARTS(r.v[p_] = m[p_] ? a.v[p_] : b.v[p_])  // (a blend)
    return r;
}
SUBPIX_CHUNK_INLINE FloatChunk FloatChunk::abs() const { FloatChunk r; SUBPIX_PARTS(r.v[p_] = (VecF)((VecI)v[p_] & 0x7fffffff)) return r; }
SUBPIX_CHUNK_INLINE bool ChunkMask::any() const
{
    VecI a = m[0];
    for (int p_ = 1; p_ < kParts; p_++) a |= m[p_];
    int r = 0;
    for (int j = 0; j < kLanes; j++) r |= a[j];
    return r != 0;
}
SUBPIX_CHUNK_INLINE ChunkMask operator&(const ChunkMask& a, const ChunkMask& b) { ChunkMask r; SUBPIX_PARTS(r.m[p_] = a.m[p_] & b.m[p_]) return r; }
SUBPIX_CHUNK_INLINE ChunkMask operator|(const ChunkMask& a, const ChunkMask& b) { ChunkMask r; SUBPIX_PARTS(r.m[p_] = a.m[p_] | b.m[p_]) return r; }
SUBPIX_CHUNK_INLINE ChunkMask operator^(const ChunkMask& a, const ChunkMask& b) { ChunkMask r; SUBPIX_PARTS(r.m[p_] = a.m[p_] ^ b.m[p_]) return r; }
SUBPIX_CHUNK_INLINE ChunkMask operator~(const ChunkMask& a) { ChunkMask r; SUBPIX_PARTS(r.m[p_] = ~a.m[p_]) return r; }
//! the sum of the lanes (the parts first, then the lanes of one vector)
SUBPIX_CHUNK_INLINE double laneSum(const FloatChunk& x)
{
    VecF s = x.v[0];
    for (int p_ = 1; p_ < kParts; p_++) s += x.v[p_];
    double r = 0;
    for (int j = 0; j < kLanes; j++) r += s[j];
    return r;
}
#else
#  define SUBPIX_BINOP(op) \
    SUBPIX_CHUNK_INLINE FloatChunk operator op(const FloatChunk& a, const FloatChunk& b) { FloatChunk r; for (int i = 0; i < kChunk; i++) r.v[i] = a.v[i] op b.v[i]; return r; } \
    SUBPIX_CHUNK_INLINE FloatChunk operator op(const FloatChunk& a, float b) { FloatChunk r; for (int i = 0; i < kChunk; i++) r.v[i] = a.v[i] op b; return r; } \
    SUBPIX_CHUNK_INLINE FloatChunk operator op(float a, const FloatChunk& b) { FloatChunk r; for (int i = 0; i < kChunk; i++) r.v[i] = a op b.v[i]; return r; }
#  define SUBPIX_CMPOP(op) \
    SUBPIX_CHUNK_INLINE ChunkMask operator op(const FloatChunk& a, const FloatChunk& b) { ChunkMask r; for (int i = 0; i < kChunk; i++) r.m[i] = a.v[i] op b.v[i] ? -1 : 0; return r; } \
    SUBPIX_CHUNK_INLINE ChunkMask operator op(const FloatChunk& a, float b) { ChunkMask r; for (int i = 0; i < kChunk; i++) r.m[i] = a.v[i] op b ? -1 : 0; return r; }
SUBPIX_CHUNK_INLINE FloatChunk operator-(const FloatChunk& a) { FloatChunk r; for (int i = 0; i < kChunk; i++) r.v[i] = -a.v[i]; return r; }
SUBPIX_CHUNK_INLINE FloatChunk ChunkMask::select(const FloatChunk& a, const FloatChunk& b) const
{
    FloatChunk r; for (int i = 0; i < kChunk; i++) r.v[i] = m[i] ? a.v[i] : b.v[i]; return r;
}
SUBPIX_CHUNK_INLINE FloatChunk FloatChunk::abs() const { FloatChunk r; for (int i = 0; i < kChunk; i++) r.v[i] = std::abs(v[i]); return r; }
SUBPIX_CHUNK_INLINE bool ChunkMask::any() const { int r = 0; for (int i = 0; i < kChunk; i++) r |= m[i]; return r != 0; }
SUBPIX_CHUNK_INLINE ChunkMask operator&(const ChunkMask& a, const ChunkMask& b) { ChunkMask r; for (int i = 0; i < kChunk; i++) r.m[i] = a.m[i] & b.m[i]; return r; }
SUBPIX_CHUNK_INLINE ChunkMask operator|(const ChunkMask& a, const ChunkMask& b) { ChunkMask r; for (int i = 0; i < kChunk; i++) r.m[i] = a.m[i] | b.m[i]; return r; }
SUBPIX_CHUNK_INLINE ChunkMask operator^(const ChunkMask& a, const ChunkMask& b) { ChunkMask r; for (int i = 0; i < kChunk; i++) r.m[i] = a.m[i] ^ b.m[i]; return r; }
SUBPIX_CHUNK_INLINE ChunkMask operator~(const ChunkMask& a) { ChunkMask r; for (int i = 0; i < kChunk; i++) r.m[i] = ~a.m[i]; return r; }
SUBPIX_CHUNK_INLINE double laneSum(const FloatChunk& x) { double s = 0; for (int i = 0; i < kChunk; i++) s += x.v[i]; return s; }
#endif
SUBPIX_BINOP(+)
SUBPIX_BINOP(-)
SUBPIX_BINOP(*)
SUBPIX_BINOP(/)
SUBPIX_CMPOP(<)
SUBPIX_CMPOP(>)
SUBPIX_CMPOP(>=)
SUBPIX_CMPOP(<=)
#undef SUBPIX_BINOP
#undef SUBPIX_CMPOP

SUBPIX_CHUNK_INLINE FloatChunk& FloatChunk::operator+=(const FloatChunk& b) { *this = *this + b; return *this; }
//! -1, 0 or +1 per lane
SUBPIX_CHUNK_INLINE FloatChunk FloatChunk::sign() const
{
    const FloatChunk z = FloatChunk::Zero();
    return (*this > z).select(FloatChunk(1.f), (*this < z).select(FloatChunk(-1.f), z));
}

/** An accumulator of chunks folded to one native vector: a chunk's parts are summed before they are
added (one load and store per chunk, not one per part: the normal equations' sums do not fit in
registers); sum() adds its lanes in double. */
struct LaneAcc
{
#ifdef SUBPIX_CHUNK_VECTOR
    VecF v;
    SUBPIX_CHUNK_INLINE LaneAcc() : v(VecF{}) {}
    SUBPIX_CHUNK_INLINE void add(const FloatChunk& a)
    {
        VecF s = a.v[0];
        for (int p_ = 1; p_ < kParts; p_++) s += a.v[p_];
        v += s;
    }
    SUBPIX_CHUNK_INLINE void addProduct(const FloatChunk& a, const FloatChunk& b)
    {
        VecF s = a.v[0] * b.v[0];
        for (int p_ = 1; p_ < kParts; p_++) s += a.v[p_] * b.v[p_];
        v += s;
    }
    SUBPIX_CHUNK_INLINE double sum() const
    {
        double r = 0;
        for (int j = 0; j < kLanes; j++) r += v[j];
        return r;
    }
#else
    float v[kChunk];
    SUBPIX_CHUNK_INLINE LaneAcc() { for (int i = 0; i < kChunk; i++) v[i] = 0.f; }
    SUBPIX_CHUNK_INLINE void add(const FloatChunk& a) { for (int i = 0; i < kChunk; i++) v[i] += a.v[i]; }
    SUBPIX_CHUNK_INLINE void addProduct(const FloatChunk& a, const FloatChunk& b) { for (int i = 0; i < kChunk; i++) v[i] += a.v[i] * b.v[i]; }
    SUBPIX_CHUNK_INLINE double sum() const { double r = 0; for (int i = 0; i < kChunk; i++) r += v[i]; return r; }
#endif
};

//! the kChunk floats at x (any alignment), and their store at out: whole native vectors (a copy
//! through memory, as std::memcpy into the chunk compiles to, costs a store and a load per part)
#ifdef SUBPIX_CHUNK_VECTOR
typedef float VecFUnaligned __attribute__((vector_size(kVecBytes), aligned(4), may_alias));
SUBPIX_CHUNK_INLINE FloatChunk loadChunk(const float* x)
{
    FloatChunk r;
    SUBPIX_PARTS(r.v[p_] = *reinterpret_cast<const VecFUnaligned*>(x + p_ * kLanes))
    return r;
}
SUBPIX_CHUNK_INLINE void storeChunk(const FloatChunk& x, float* out)
{
    SUBPIX_PARTS(*reinterpret_cast<VecFUnaligned*>(out + p_ * kLanes) = x.v[p_])
}
#else
SUBPIX_CHUNK_INLINE FloatChunk loadChunk(const float* x)
{
    FloatChunk r;
    std::memcpy(r.v, x, sizeof(float) * kChunk);
    return r;
}
SUBPIX_CHUNK_INLINE void storeChunk(const FloatChunk& x, float* out) { std::memcpy(out, x.v, sizeof(float) * kChunk); }
#endif

SUBPIX_CHUNK_INLINE FloatChunk mathAbs(const FloatChunk& x) { return x.abs(); }
SUBPIX_CHUNK_INLINE FloatChunk mathMax(const FloatChunk& x, float s) { return (x > s).select(x, FloatChunk(s)); }
SUBPIX_CHUNK_INLINE FloatChunk mathSelectNonNeg(const FloatChunk& x, const FloatChunk& a, const FloatChunk& b) { return (x >= 0.f).select(a, b); }
SUBPIX_CHUNK_INLINE FloatChunk mathSelectPositive(const FloatChunk& x, const FloatChunk& a, const FloatChunk& b) { return (x > 0.f).select(a, b); }

/** exp per lane, relative error ~2 ulp: x = n ln2 + r with |r| <= ln2/2 (n by the round-to-nearest
of adding 1.5 * 2^23), a degree-6 polynomial for exp(r) (Cephes expf), 2^n from the exponent bits.
Inputs are clamped to [-87.3, 88.3]: exp(-87.3) ~ 1.2e-38 (smallest normal), exp(88.3) < FLT_MAX. */
SUBPIX_CHUNK_INLINE FloatChunk mathExp(const FloatChunk& x0)
{
    const FloatChunk lo(-87.3f), hi(88.3f);
    const FloatChunk x = (x0 < lo).select(lo, (x0 > hi).select(hi, x0));
    const float kRound = 12582912.f;  // 1.5 * 2^23
    const FloatChunk n = (x * 1.44269504088896341f + kRound) - kRound;
    const FloatChunk r = (x - n * 0.693359375f) + n * 2.12194440e-4f;
    FloatChunk y = 1.9875691500e-4f;
    y = y * r + 1.3981999507e-3f;
    y = y * r + 8.3334519073e-3f;
    y = y * r + 4.1665795894e-2f;
    y = y * r + 1.6666665459e-1f;
    y = y * r + 5.0000001201e-1f;
    y = (y * r) * r + r + 1.f;
    FloatChunk scale;
#ifdef SUBPIX_CHUNK_VECTOR
    SUBPIX_PARTS(scale.v[p_] = (VecF)((__builtin_convertvector(n.v[p_], VecI) + 127) << 23))
#else
    for (int i = 0; i < kChunk; i++)
    {
        const int32_t e = ((int32_t)n.v[i] + 127) << 23;
        std::memcpy(&scale.v[i], &e, sizeof(e));
    }
#endif
    return y * scale;
}

//! tanh(x) = 1 - 2 / (exp(2x) + 1), saturating to +-1
SUBPIX_CHUNK_INLINE FloatChunk mathTanh(const FloatChunk& x)
{
    return 1.f - 2.f / (mathExp(x * 2.f) + 1.f);
}

//! square root per lane of max(x, 0) (NaN stays NaN): the native vector instruction on x86 (one
//! per part; lane by lane, the libm call costs a lane's extraction and insertion each), else libm's
SUBPIX_CHUNK_INLINE FloatChunk mathSqrt(const FloatChunk& x)
{
    const FloatChunk y = (x < 0.f).select(FloatChunk::Zero(), x);
#if defined(SUBPIX_CHUNK_VECTOR) && defined(__SSE2__)
    FloatChunk r;
#  if defined(__AVX512F__)
    SUBPIX_PARTS(r.v[p_] = (VecF)_mm512_sqrt_ps((__m512)y.v[p_]))
#  elif defined(__AVX__)
    SUBPIX_PARTS(r.v[p_] = (VecF)_mm256_sqrt_ps((__m256)y.v[p_]))
#  else
    SUBPIX_PARTS(r.v[p_] = (VecF)_mm_sqrt_ps((__m128)y.v[p_]))
#  endif
    return r;
#else
    FloatChunk r;
    for (int i = 0; i < kChunk; i++) r[i] = std::sqrt(y[i]);
    return r;
#endif
}

} // namespace SUBPIX_SIMD_NS

template<> struct MathScalar<SUBPIX_SIMD_NS::FloatChunk> { typedef float type; };

}} // namespace cv::subpix

#endif
