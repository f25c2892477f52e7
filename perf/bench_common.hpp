// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The benchmark study's shared parts: the paper's camera and board (Sec. 4.1), the trials (exact
// renders with the robustness study's conditions), the Cramér–Rao bound, the methods, statistics.
// Only the public API (opencv2/subpix.hpp) is used, except by bench_floor.cpp.
#ifndef SUBPIX_BENCH_COMMON_HPP
#define SUBPIX_BENCH_COMMON_HPP

#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/subpix.hpp>

#include <algorithm>
#include <chrono>
#include <functional>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace bench {
using namespace cv;

// ---- the paper's synthetic camera and board (Sec. 4.1, Table 1)
const double kF = 7000, kCx = 1296, kCy = 972;
const Size kBoardSquares(10, 8);
const double kSquare = 20.0;  // mm
const int kWin = 15;          // 31x31 window

struct Trial
{
    Mat image;          // 8-bit patch
    Mat scene;          // the render before the sensor (float gray levels; sensorImage)
    Point2d truth;      // true corner, patch coordinates
    Point2d init;       // initial corner, patch coordinates
    double alpha, beta; // true edge inclinations (image)
    double gMin, gMax;
    Point origin;       // patch origin in the full image
    bool lCorner = false; // a corner of one dark square (wedge {chi(alpha) > 0, chi(beta) > 0})
    Mat K, dist;          // the camera of the patch (principal point in patch coordinates)
    bool fisheye = false;
};

//! the camera of a study: the paper's pinhole (with the distortion of the sweep) or the fisheye lens
struct Camera
{
    Mat K, dist;
    bool fisheye = false;
    Size size = Size(2592, 1944);
};

// ---- the robustness study's conditions: what light, sensor, codec and optics do to the ideal corner
enum ConditionKind { C_IDEAL, C_RAMP, C_FALLOFF, C_CLIP, C_JPEG, C_DEFOCUS, C_MOTION, C_POISSON, C_BAYER, C_SHARPEN };
struct Condition
{
    const char* name;
    int kind;
    double amount;  // ramp/falloff: share of the contrast per 31 px; clip: the bright level's excess over 255
                    // as a share of the visible contrast; JPEG: quality; defocus: disk radius (px); motion: length (px);
                    // Poisson: the read noise's share of the noise at gray level 128; Bayer: JPEG quality after
                    // the demosaicing (0: none); sharpen: the unsharp mask's amount (radius 1 px)
};

const int kHiRes = 4;  // defocus and motion blur: rendered at 4x the resolution, blurred, then pixel-integrated

// ---- the fisheye sweep's lens: cv::fisheye, f = 2000 px, a 180-degree field (image circle of
// radius 3190 px on a 6400 x 6400 sensor); theta_d = theta (1 + k1 theta^2 + ... + k4 theta^8)
const double kFisheyeF = 2000, kFisheyeK[4] = {0.02, -0.004, 0.0005, -0.00003};
const double kFisheyeDistance = 700;  // mm from the camera to the board centre (57 px squares facing it)

//! the methods of every study, then (M_LENS, the lens studies only) the default call given the lens
enum Method { M_CORNERSUBPIX = 0, M_EXACT, M_TANH, M_CURVED, M_COUNT, M_LENS = M_COUNT, M_WITH_LENS };

const TermCriteria kCrit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);

struct Stats
{
    std::vector<double> err;
    int failures = 0;
    double rms() const { double s = 0; for (double e : err) s += e * e; return err.empty() ? 0 : std::sqrt(s / err.size()); }
    double p95() const
    {
        if (err.empty()) return 0;
        std::vector<double> e = err; std::sort(e.begin(), e.end());
        return e[std::min(e.size() - 1, (size_t)std::ceil(0.95 * e.size()) - 1)];
    }
};

//! e^T C^-1 e for the error e of the first corner of a cornerSubPixModelEx result with its reported
//! position covariance C (CORNER_COL_COV_*); infinity when C is not positive definite
inline double mahalanobis2(const Mat& res, Point2d e)
{
    const double a = res.at<double>(0, CORNER_COL_COV_XX), b = res.at<double>(0, CORNER_COL_COV_XY), d = res.at<double>(0, CORNER_COL_COV_YY);
    const double det = a * d - b * b;
    if (!(a > 0 && det > 0)) return std::numeric_limits<double>::infinity();
    return (d * e.x * e.x - 2 * b * e.x * e.y + a * e.y * e.y) / det;
}

extern const char* const kMethodName[M_WITH_LENS];

Mat cameraMatrix();
Matx33d eulerToR(double yaw, double pitch, double roll);
Camera paperCamera(const Mat& dist);
//! the PSF of a defocus or a linear motion at kHiRes x the resolution, normalised to sum 1
Mat hiResPsf(const Condition& c, double phi);
//! the sensor's and the camera's image of a render (noise, 8 bits, cond's sensor and codec)
void sensorImage(RNG& rng, const Mat& f, double noise, const Condition* cond, Mat& image);
//! the rest of a trial once the pose and the corner (i, j) are drawn (see bench_common.cpp)
bool finishTrial(RNG& rng, const Camera& cam, const Mat& rvec, const Mat& tvec, Size board, int i, int j, bool lCorner,
                 double psf, double noise, Trial& tr, const Condition* cond = 0);
//! one trial of the paper's protocol (Table 1): a random pose and inner corner, rendered exactly
Trial makeTrial(RNG& rng, double psf, double noise, const Mat& dist, const Vec3d* fixedT = 0, bool lCorner = false,
                const Condition* cond = 0);
Camera fisheyeCamera();
//! a corner of the fisheye sweep at the field angle theta (rad)
Trial makeFisheyeTrial(RNG& rng, double psf, double noise, double theta);
//! Cramér–Rao bound of the radial position error of a trial (cv::cornerPositionCRLB)
//! (censored: 8-bit data, levels below 0.5 or above 254.5 censored, as clipping leaves them)
//! (cov: the bound's 2x2 position covariance)
double crlb(const Trial& tr, double psf, double noise, bool curved = false, int win = kWin, bool planes = false,
            bool censored = false, Matx22d* cov = 0);
//! refines tr.init with cornerSubPixModelEx and the given parameters; false when it reports a failure
bool refineWith(const Trial& tr, const CornerModelParams& prm, Point2d& out);
//! refines tr.init with a method; false when the method reports a failure
bool refine(Method m, const Trial& tr, Point2d& out, bool threads = false);
//! the paper's camera with distortion dist (board centre at *t, or random)
void runCell(RNG& rng, int trials, double psf, double noise, const Mat& dist, const Vec3d* t, Stats* st, double& crlbRms,
             double* crlbCurvedRms = 0, int methods = M_COUNT);
//! a study's markdown heading and the command that regenerates it
std::string header(const std::string& title, const std::string& cmd);
//! the diagnostic switches of the environment (SUBPIX_BENCH_*), read once
struct Diagnostics
{
    int supersample = 0;  // SUBPIX_BENCH_SUPERSAMPLE: the renders' supersampling (0: 16)
    int quadrature = 0;   // SUBPIX_BENCH_QUADRATURE: CornerModelParams::pixelQuadrature of the model methods
    bool verbose = false; // SUBPIX_BENCH_VERBOSE: failures on stderr
    bool iterations = false;  // SUBPIX_BENCH_ITERS: iterations on stderr
};
const Diagnostics& diagnostics();

// ---- statistics
//! the median (the upper one of an even count)
double medianOf(std::vector<double> v);
//! the p-quantile of v, nearest rank (rounded)
double pct(std::vector<double> v, double p);
//! P(|e| > r) for a zero-mean Gaussian e with the 2x2 covariance C (0 when C is not positive definite)
double gaussianTail(const Matx22d& C, double r);
//! the 2.5 % and 97.5 % points of stat over 2000 bootstrap resamples of its n trials (a fixed seed):
//! stat gets the resampled trials' indices
Vec2d bootstrap95(int n, const std::function<double(const std::vector<int>&)>& stat);
//! RMS distance of a to truth (a shifted by shift)
double rmsError(const std::vector<Point2f>& a, const std::vector<Point2f>& truth, Point2f shift = Point2f());

//! runs the methods below `methods` on the same trials (from make()); errors > 0.5 px or reported
//! failures count as failures (and are left out of RMS/p95, so that a few failures do not hide the
//! accuracy of the rest)
template<class MakeTrial>
void runTrials(int trials, double psf, double noise, int methods, MakeTrial make, Stats* st, double& crlbRms,
               double* crlbCurvedRms)
{
    double c2 = 0, cc2 = 0;
    for (int k = 0; k < trials; k++)
    {
        const Trial tr = make();
        const double b = crlb(tr, psf, noise);
        c2 += b * b;
        if (crlbCurvedRms) { const double bc = crlb(tr, psf, noise, true); cc2 += bc * bc; }
        for (int m = 0; m < methods; m++)
        {
            Point2d r;
            const bool ok = refine((Method)m, tr, r);
            const double e = std::hypot(r.x - tr.truth.x, r.y - tr.truth.y);
            if (!ok || e > 0.5) { st[m].failures++; if (diagnostics().verbose) std::cerr << "fail " << kMethodName[m] << " ok=" << ok << " err=" << e << "\n"; }
            else st[m].err.push_back(e);
        }
    }
    crlbRms = std::sqrt(c2 / trials);
    if (crlbCurvedRms) *crlbCurvedRms = std::sqrt(cc2 / trials);
}

// ---- the studies (one file each), each returning its markdown
std::string accuracy(int trials);
std::string robustness(int trials);
std::string coverage(int trials);
//! neighbouring corners inside the window: error vs winSize on boards with small squares (bench_neighbours.cpp)
std::string neighbours(int boards);
std::string distortion(int trials);
std::string fisheyeSweep(int trials);
std::string lcorners(int trials);
std::string features(const std::string& dataDir);
std::string windowSpeed();
std::string speed(int trials);
std::string pnp(int trials);
std::string pose(int trials);
std::string poseCovariance(int trials);
int plots(const std::string& dir);
//! the time of one model-kernel pass over a (2 win + 1)^2 window (bench_floor.cpp)
double kernelPassMicros(int win, int model);
//! the name of the kernel this CPU runs (bench_floor.cpp)
const char* kernelName();

} // namespace bench

#endif
