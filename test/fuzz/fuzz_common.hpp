// Shared helpers of the fuzz targets: structured inputs from the fuzzer's bytes.
#ifndef SUBPIX_FUZZ_COMMON_HPP
#define SUBPIX_FUZZ_COMMON_HPP

#include <fuzzer/FuzzedDataProvider.h>
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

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

//! property violated: print and abort so that libFuzzer records the input
#define FUZZ_CHECK(cond, msg) do { if (!(cond)) { std::fprintf(stderr, "property violated: %s (%s)\n", msg, #cond); std::abort(); } } while (0)

//! one-time setup: single thread keeps runs reproducible and fast
inline void fuzzInit()
{
    static bool done = false;
    if (!done) { cv::setNumThreads(1); done = true; }
}

#endif
