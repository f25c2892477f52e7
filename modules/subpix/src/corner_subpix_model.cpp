// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// cornerSubPixModelEx / cornerSubPixModel: validation, settings and the parallel loop over the corners.
#include "precomp.hpp"
#include "corner_stage.hpp"

#include <memory>

namespace cv {

namespace subpix {
//! a neighbour's cell line is this much farther from its fitted corner (px): the fits' spread and
//! the bias the neighbours' own windows leave
constexpr double kFittedSlack = 0.3;
}

namespace {

//! what every corner of one call shares: the image, the settings, the window and zero zone
struct CornerCall
{
    const Mat& img;
    const subpix::FitSettings& s;
    Size win, zz;
};

//! the first fit of every corner on the caller's window (CornerRefinement::start)
class CornerStartBody : public ParallelLoopBody
{
public:
    CornerStartBody(const CornerCall& call, const Point2d* pts, subpix::CornerStart* starts)
        : call_(call), pts_(pts), starts_(starts) {}

    void operator()(const Range& range) const CV_OVERRIDE
    {
        // scratch buffers of this thread, kept between calls (every buffer is rewritten before it
        // is read: the results do not depend on what a previous call left in them)
        static thread_local subpix::WindowData w;
        static thread_local subpix::StageData scratch;
        for (int n = range.start; n < range.end; n++)
            starts_[n] = subpix::CornerRefinement(call_.img, pts_[n], call_.win, call_.zz, call_.s, w, scratch).start();
    }

private:
    const CornerCall& call_;
    const Point2d* pts_;
    subpix::CornerStart* starts_;
};

//! then the rest of each corner (CornerRefinement::finish), its neighbours where the first fits put them
class CornerFinishBody : public ParallelLoopBody
{
public:
    CornerFinishBody(const CornerCall& call, const std::vector<Point2d>& pts, const std::vector<subpix::CornerStart>& starts,
                     const subpix::CornerIndex* index, Point2d* out, double* res)
        : call_(call), pts_(pts), starts_(starts), index_(index), out_(out), res_(res) {}

    void operator()(const Range& range) const CV_OVERRIDE
    {
        static thread_local subpix::WindowData w;
        static thread_local subpix::StageData scratch;
        static thread_local std::vector<int> near;
        static thread_local std::vector<subpix::Neighbour> neighbours;
        for (int n = range.start; n < range.end; n++)
        {
            // (the first fits of all corners are done: the same neighbours for any thread count)
            neighbours.clear();
            if (index_) index_->near(n, near);
            for (size_t k = 0; index_ && k < near.size(); k++)
            {
                const subpix::CornerStart& q = starts_[near[k]];
                const bool fitted = q.fit.status < CORNER_FAILED;
                neighbours.push_back(subpix::Neighbour{fitted ? q.c1 : pts_[near[k]], fitted ? subpix::kFittedSlack : subpix::kInputSlack});
            }
            const Point2d c0 = pts_[n];
            Point2d c1;
            const subpix::CornerFit fit = subpix::CornerRefinement(call_.img, c0, call_.win, call_.zz, call_.s, w, scratch).finish(starts_[n], neighbours, c1);
            writeRow(fit, c0, c1, res_ + (size_t)n * CORNER_RESULT_COLS);
            if (fit.status < CORNER_FAILED) out_[n] = c1;  // (else the input position kept)
        }
    }

private:
    //! the result row of a corner (#CornerResultColumn)
    static void writeRow(const subpix::CornerFit& fit, Point2d c0, Point2d c1, double* row)
    {
        std::fill(row, row + CORNER_RESULT_COLS, 0.0);
        row[CORNER_COL_RMSE] = -1;
        row[CORNER_COL_STATUS] = fit.status;
        row[CORNER_COL_ITERATIONS] = fit.iterations;
        row[CORNER_COL_TYPE] = fit.status >= CORNER_FAILED ? -1 : fit.type;
        row[CORNER_COL_NOISE] = fit.noise;
        if (fit.status >= CORNER_FAILED)
            return;
        row[CORNER_COL_SHIFT] = std::sqrt((c1.x - c0.x) * (c1.x - c0.x) + (c1.y - c0.y) * (c1.y - c0.y));
        if (fit.status == CORNER_GRADIENT)
            return;  // no model columns
        row[CORNER_COL_RMSE] = fit.rmse;
        row[CORNER_COL_SIGMA] = fit.sigma;
        row[CORNER_COL_ALPHA] = fit.alpha;
        row[CORNER_COL_BETA] = fit.beta;
        row[CORNER_COL_GAIN] = fit.gain;
        row[CORNER_COL_OFFSET] = fit.offset;
        row[CORNER_COL_CURV_A] = fit.curvA;
        row[CORNER_COL_CURV_B] = fit.curvB;
        row[CORNER_COL_COV_XX] = fit.repXX;
        row[CORNER_COL_COV_XY] = fit.repXY;
        row[CORNER_COL_COV_YY] = fit.repYY;
        row[CORNER_COL_OFFSET_U] = fit.offsetU;
        row[CORNER_COL_OFFSET_V] = fit.offsetV;
        row[CORNER_COL_GAIN_U] = fit.gainU;
        row[CORNER_COL_GAIN_V] = fit.gainV;
    }

    const CornerCall& call_;
    const std::vector<Point2d>& pts_;
    const std::vector<subpix::CornerStart>& starts_;
    const subpix::CornerIndex* index_;
    Point2d* out_;
    double* res_;
};

} // namespace

//! the checks of the arguments, once, up front: a clear cv::Exception for each bad one
static void validateArguments(const Mat& img, Size winSize, Size zeroZone, const CornerModelParams& params)
{
    subpix::checkImageAndParams(img, params, "cornerSubPixModel");
    CV_CheckGE(winSize.width, 2, "cornerSubPixModel: winSize.width must be at least 2");
    CV_CheckGE(winSize.height, 2, "cornerSubPixModel: winSize.height must be at least 2");
    CV_CheckLE(winSize.width * 2 + 1, img.cols, "cornerSubPixModel: the window is wider than the image");
    CV_CheckLE(winSize.height * 2 + 1, img.rows, "cornerSubPixModel: the window is taller than the image");
    CV_CheckLT(zeroZone.width, winSize.width, "cornerSubPixModel: zeroZone must be smaller than winSize");
    CV_CheckLT(zeroZone.height, winSize.height, "cornerSubPixModel: zeroZone must be smaller than winSize");
    CV_Check(params.model, params.model == CORNER_MODEL_EXACT || params.model == CORNER_MODEL_TANH,
             "cornerSubPixModel: unknown CornerModelParams::model");
    CV_Check(params.cornerType, params.cornerType >= CORNER_TYPE_AUTO && params.cornerType <= CORNER_TYPE_L,
             "cornerSubPixModel: CornerModelParams::cornerType must be CORNER_TYPE_AUTO, CORNER_TYPE_X or CORNER_TYPE_L");
    CV_Check(params.model, !params.curvedEdges || params.model == CORNER_MODEL_EXACT,
             "cornerSubPixModel: CornerModelParams::curvedEdges needs CORNER_MODEL_EXACT");
    CV_Check(params.pixelQuadrature, params.pixelQuadrature >= 1 && params.pixelQuadrature <= 4,
             "cornerSubPixModel: CornerModelParams::pixelQuadrature must be 1..4");
    CV_Check(params.initialSigma, params.initialSigma <= 0 || (params.initialSigma > subpix::kMinSigma && params.initialSigma < std::max(winSize.width, winSize.height)),
             "cornerSubPixModel: CornerModelParams::initialSigma must be <= 0 (estimated) or in (0.1, winSize)");
    CV_Check(params.tanhRho, params.tanhRho > 0 && params.tanhRho < 10, "cornerSubPixModel: CornerModelParams::tanhRho must be in (0, 10)");
    CV_Check(params.illumination, params.illumination >= CORNER_LIGHT_UNIFORM && params.illumination <= CORNER_LIGHT_PLANES,
             "cornerSubPixModel: CornerModelParams::illumination must be CORNER_LIGHT_UNIFORM, CORNER_LIGHT_AUTO or CORNER_LIGHT_PLANES");
    CV_Check(params.minSNR, std::isfinite(params.minSNR), "cornerSubPixModel: CornerModelParams::minSNR must be finite");
    if (params.cameraMatrix.empty() && (!params.distCoeffs.empty() || params.fisheye))
        CV_Error(Error::StsBadArg, "cornerSubPixModel: CornerModelParams::distCoeffs and fisheye need CornerModelParams::cameraMatrix");
}


void cornerSubPixModelEx(InputArray _image, InputOutputArray _corners, Size winSize, Size zeroZone,
                         TermCriteria criteria, OutputArray _results, const CornerModelParams& params)
{
    CV_INSTRUMENT_REGION();

    const Mat img = _image.getMat();
    validateArguments(img, winSize, zeroZone, params);
    subpix::CallerCorners corners(_corners);
    const int count = corners.count;
    CV_Check(count, count >= 0, "cornerSubPixModel: corners must be std::vector<Point2f> or an N×1 / 1×N CV_32FC2 / CV_64FC2 matrix");

    // the corner's shift limit: half the window (at least 2 px)
    subpix::FitSettings s = subpix::fitSettings(img.depth(), criteria, std::max(2.0, 0.5 * std::min(winSize.width, winSize.height)), params);
    s.correlatedNoise = params.correlatedNoise && _results.needed();  // (only the results report a covariance)
    // the calibrated lens: only a distorting one changes the fit (a pinhole's lines are straight)
    std::unique_ptr<subpix::Lens> lens;
    if (!params.cameraMatrix.empty())
    {
        lens.reset(new subpix::Lens(params.cameraMatrix, params.distCoeffs, params.fisheye, "cornerSubPixModel"));
        if (lens->distorted()) s.lens = lens.get();
    }

    std::vector<Point2d> pts(corners.pts);

    // N x CORNER_RESULT_COLS also for N = 0
    Mat results;
    if (_results.needed())
    {
        _results.create(count, CORNER_RESULT_COLS, CV_64F);
        results = _results.getMat();
    }
    const bool copyBack = _results.needed() && !results.isContinuous();  // a caller's ROI
    if (!_results.needed() || copyBack)
        results = Mat(count, CORNER_RESULT_COLS, CV_64F);
    if (count > 0)
    {
        // two passes: the first fit of every corner, then the rest, where the neighbours (other
        // corners on a corner's edges) are the first fits' corners
        const std::vector<Point2d> input(pts);
        std::vector<subpix::CornerStart> starts(count);
        std::unique_ptr<subpix::CornerIndex> index;
        if (params.neighbourCells && count > 1)
            index.reset(new subpix::CornerIndex(input, subpix::neighbourRadius(winSize.width, winSize.height)));
        const CornerCall call{img, s, winSize, zeroZone};
        CornerStartBody first(call, input.data(), starts.data());
        CornerFinishBody rest(call, input, starts, index.get(), pts.data(), results.ptr<double>());
        if (params.useThreads)
        {
            parallel_for_(Range(0, count), first);
            parallel_for_(Range(0, count), rest);
        }
        else
        {
            first(Range(0, count));
            rest(Range(0, count));
        }
    }
    corners.writeBack(pts);
    if (copyBack)
        results.copyTo(_results.getMat());
}

void cornerSubPixModel(InputArray image, InputOutputArray corners, Size winSize, Size zeroZone,
                       TermCriteria criteria)
{
    CV_INSTRUMENT_REGION();
    cornerSubPixModelEx(image, corners, winSize, zeroZone, criteria, noArray(), CornerModelParams());
}

} // namespace cv
