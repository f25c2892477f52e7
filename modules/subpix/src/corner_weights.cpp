// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// cornerWeights: the boxplot self-check of paper Eq. 12, and information weights.
#include "precomp.hpp"

namespace cv {

namespace {

//! quantile by linear interpolation between order statistics (Hyndman–Fan type 7), sorted input
double quantile7(const std::vector<double>& sorted, double p)
{
    const double h = (sorted.size() - 1) * p;
    const size_t lo = (size_t)std::floor(h);
    const size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (h - lo) * (sorted[hi] - sorted[lo]);
}

} // namespace

void cornerWeights(InputArray _results, OutputArray _weights, int method, double whisker)
{
    CV_INSTRUMENT_REGION();
    CV_Check(whisker, whisker > 0 && std::isfinite(whisker), "cornerWeights: whisker must be positive and finite");
    CV_Check(method, method == CORNER_WEIGHTS_BOXPLOT || method == CORNER_WEIGHTS_INFORMATION,
             "cornerWeights: unknown method");
    Mat res;
    _results.getMat().convertTo(res, CV_64F);
    const bool full = res.cols == CORNER_RESULT_COLS && res.channels() == 1;
    int n;
    if (full) n = res.rows;
    else
    {
        CV_Check(res.channels(), res.empty() || res.channels() == 1, "cornerWeights: results must be single-channel");
        CV_Check(res.total(), res.empty() || res.rows == 1 || res.cols == 1,
                 "cornerWeights: results must be the N x CORNER_RESULT_COLS matrix of cornerSubPixModelEx or N RMSE values");
        n = (int)res.total();
        res = res.reshape(1, n);
    }
    CV_Check(method, method == CORNER_WEIGHTS_BOXPLOT || full,
             "cornerWeights: CORNER_WEIGHTS_INFORMATION needs the full result matrix of cornerSubPixModelEx");
    Mat_<double> w(n, 1, 0.0);
    std::vector<double> rmse;
    std::vector<char> ok(n, 0);
    for (int i = 0; i < n; i++)
    {
        const double e = full ? res.at<double>(i, CORNER_COL_RMSE) : res.at<double>(i, 0);
        // refined by a model fit (the gradient fallback has no fit RMSE)
        const double st = full ? res.at<double>(i, CORNER_COL_STATUS) : 0.0;
        const bool refined = !full || (st < CORNER_FAILED && st != CORNER_GRADIENT);
        CV_Check(e, !refined || (std::isfinite(e) && e >= 0), "cornerWeights: RMSE values must be finite and non-negative");
        if (refined) { ok[i] = 1; rmse.push_back(e); }
    }
    if (!rmse.empty())
    {
        std::sort(rmse.begin(), rmse.end());
        const double q1 = quantile7(rmse, 0.25), q3 = quantile7(rmse, 0.75), iqr = q3 - q1;
        const double lo = q1 - whisker * iqr, hi = q3 + whisker * iqr;
        for (int i = 0; i < n; i++)
        {
            if (!ok[i]) continue;
            const double e = full ? res.at<double>(i, CORNER_COL_RMSE) : res.at<double>(i, 0);
            w(i) = (e >= lo && e <= hi) ? 1.0 : 0.0;
        }
        if (method == CORNER_WEIGHTS_INFORMATION)
        {
            // w_i = 1 / sigma_i, sigma_i^2 = half the trace of the position covariance; median 1
            std::vector<double> inv;
            for (int i = 0; i < n; i++)
            {
                if (w(i) == 0) continue;
                const double s2 = 0.5 * (res.at<double>(i, CORNER_COL_COV_XX) + res.at<double>(i, CORNER_COL_COV_YY));
                w(i) = s2 > 0 && std::isfinite(s2) ? 1 / std::sqrt(s2) : 0.0;
                if (w(i) > 0) inv.push_back(w(i));
            }
            if (!inv.empty())
            {
                std::nth_element(inv.begin(), inv.begin() + inv.size() / 2, inv.end());
                const double med = inv[inv.size() / 2];
                for (int i = 0; i < n; i++) w(i) /= med;
            }
        }
    }
    w.copyTo(_weights);
}

} // namespace cv
