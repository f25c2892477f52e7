// Shared helpers of the fuzz targets: structured inputs from the fuzzer's bytes.
#ifndef SUBPIX_FUZZ_COMMON_HPP
#define SUBPIX_FUZZ_COMMON_HPP

#include <fuzzer/FuzzedDataProvider.h>
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/subpix.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <vector>

//! a double that is sometimes NaN, +-Inf, huge or zero
inline double fuzzDouble(FuzzedDataProvider& fdp, double lo, double hi)
{
    switch (fdp.ConsumeIntegralInRange<int>(0, 15))
    {
    case 0: return std::numeric_limits<double>::quiet_NaN();
    case 1: return std::numeric_limits<double>::infinity();
    case 2: return -std::numeric_limits<double>::infinity();
    case 3: return fdp.ConsumeBool() ? 1e300 : -1e300;
    case 4: return 0.0;
    default: return lo + (hi - lo) * fdp.ConsumeProbability<double>();
    }
}

//! an image format the functions take: depth 8U, 16U, 32F or 64F, 1, 3 or 4 channels
inline void fuzzFormat(FuzzedDataProvider& fdp, int& depth, int& cn)
{
    const int depths[4] = {CV_8U, CV_16U, CV_32F, CV_64F}, cns[3] = {1, 3, 4};
    depth = depths[fdp.ConsumeIntegralInRange<int>(0, 3)];
    cn = cns[fdp.ConsumeIntegralInRange<int>(0, 2)];
}

//! the gray levels f (CV_64F) at the given depth and channel count, for float depths sometimes with
//! up to 20 pixels NaN or Inf
inline cv::Mat fuzzImage(FuzzedDataProvider& fdp, cv::Mat f, int depth, int cn, cv::RNG& rng)
{
    if ((depth == CV_32F || depth == CV_64F) && fdp.ConsumeBool())
        for (int k = fdp.ConsumeIntegralInRange<int>(0, 20); k > 0; k--)
            f.at<double>(rng.uniform(0, f.rows), rng.uniform(0, f.cols)) = fdp.ConsumeBool() ? std::numeric_limits<double>::quiet_NaN()
                                                                                             : std::numeric_limits<double>::infinity();
    cv::Mat img;
    f.convertTo(img, depth);
    if (cn > 1) { std::vector<cv::Mat> ch(cn, img); cv::merge(ch, img); }
    return img;
}

//! property violated: print and abort so that libFuzzer records the input
#define FUZZ_CHECK(cond, msg) do { if (!(cond)) { std::fprintf(stderr, "property violated: %s (%s)\n", msg, #cond); std::abort(); } } while (0)

//! one-time setup: single thread keeps runs reproducible and fast
//! the censoring of clipped pixels: on or off, and sometimes clipping levels (empty or inverted ones too)
inline void fuzzCensoring(FuzzedDataProvider& fdp, cv::CornerModelParams& prm)
{
    prm.censorClipped = fdp.ConsumeBool();
    if (fdp.ConsumeBool())
    {
        prm.clipLow = fuzzDouble(fdp, -10, 300);
        prm.clipHigh = fuzzDouble(fdp, -10, 300);
    }
}

inline void fuzzInit()
{
    static bool done = false;
    if (!done) { cv::setNumThreads(1); done = true; }
}

#endif
