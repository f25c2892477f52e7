// Benchmark study of cornerSubPixModel: accuracy against the Cramér–Rao lower bound on the
// synthetic protocol of Yang et al. 2018, Sec. 4.1, the radial-distortion sweep (their Fig. 9),
// and speed as a ratio to cv::cornerSubPix measured in the same run on the same corners.
//
//   subpix_bench accuracy   [--trials N] [--out FILE.md]
//   subpix_bench distortion [--trials N] [--out FILE.md]   (with the lens given: the straightened fit)
//   subpix_bench fisheye    [--trials N] [--out FILE.md]   (cv::fisheye lens, field angles 0..80 degrees)
//   subpix_bench speed      [--trials N] [--out FILE.md]
//   subpix_bench windows    [--out FILE.md]   (the speed study's window-size table alone)
//   subpix_bench pnp        [--trials N] [--out FILE.md]
//   subpix_bench pose       [--trials N] [--out FILE.md]
//   subpix_bench lcorner    [--trials N] [--out FILE.md]   (L-corners vs the L-model's CRLB)
//   subpix_bench features   [--data DIR] [--out FILE.md]   (goodFeaturesToTrack corners on photos)
//   subpix_bench markers    [--trials N] [--out FILE.md]   (ArUco and ChArUco corners, bench_markers.cpp)
//   subpix_bench robustness [--trials N] [--out FILE.md]   (uneven light, clipping, JPEG, defocus, motion blur)
//   subpix_bench plot       [--outdir DIR]   (figures from DIR/accuracy.md and DIR/distortion.md)
//   subpix_bench all        [--trials N] [--outdir DIR]
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/subpix.hpp>
#include <opencv2/imgcodecs.hpp>

#include <Eigen/Dense>
#include "corner_fit.hpp"    // the model (value + Jacobian) for the Fisher information
#include "model_kernel.hpp"  // one kernel pass (the speed study's floor)
#include "bench_markers.hpp"
#include "perf_scenes.hpp"  // boards shared with opencv_perf_subpix

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace cv;

namespace {

// ---- the paper's synthetic camera and board (Sec. 4.1, Table 1)
const double kF = 7000, kCx = 1296, kCy = 972;
const Size kBoardSquares(10, 8);
const double kSquare = 20.0;  // mm
const int kWin = 15;          // 31x31 window

Mat cameraMatrix() { return (Mat_<double>(3, 3) << kF, 0, kCx, 0, kF, kCy, 0, 0, 1); }

struct Trial
{
    Mat image;          // 8-bit patch
    Point2d truth;      // true corner, patch coordinates
    Point2d init;       // initial corner, patch coordinates
    double alpha, beta; // true edge inclinations (image)
    double gMin, gMax;
    Point origin;       // patch origin in the full image
    bool lCorner = false; // a corner of one dark square (wedge {chi(alpha) > 0, chi(beta) > 0})
    Mat K, dist;          // the camera of the patch (principal point in patch coordinates)
    bool fisheye = false;
};

Matx33d eulerToR(double yaw, double pitch, double roll)
{
    const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
    const double cr = std::cos(roll), sr = std::sin(roll);
    const Matx33d Rz(cy, -sy, 0, sy, cy, 0, 0, 0, 1), Ry(cp, 0, sp, 0, 1, 0, -sp, 0, cp), Rx(1, 0, 0, 0, cr, -sr, 0, sr, cr);
    return Rz * Ry * Rx;
}

//! the camera of a study: the paper's pinhole (with the distortion of the sweep) or the fisheye lens
struct Camera
{
    Mat K, dist;
    bool fisheye = false;
    Size size = Size(2592, 1944);
};
Camera paperCamera(const Mat& dist) { Camera c; c.K = cameraMatrix(); c.dist = dist; return c; }

// ---- the robustness study's conditions: what light, sensor, codec and optics do to the ideal corner
enum ConditionKind { C_IDEAL, C_RAMP, C_FALLOFF, C_CLIP, C_JPEG, C_DEFOCUS, C_MOTION };
struct Condition
{
    const char* name;
    int kind;
    double amount;  // ramp/falloff: share of the contrast per 31 px; clip: the bright level's excess over 255
                    // as a share of the visible contrast; JPEG: quality; defocus: disk radius (px); motion: length (px)
};

const int kHiRes = 4;  // defocus and motion blur: rendered at 4x the resolution, blurred, then pixel-integrated

//! the PSF of a defocus (uniform disk of radius r px) or of a linear motion (segment of length len
//! px at angle phi), at kHiRes x the resolution, normalised to sum 1
Mat hiResPsf(const Condition& c, double phi)
{
    const double r = c.kind == C_DEFOCUS ? c.amount * kHiRes : 0.5 * c.amount * kHiRes;
    const int h = (int)std::ceil(r) + 1;
    Mat k(2 * h + 1, 2 * h + 1, CV_64F, Scalar(0));
    const int sub = 8;  // each kernel cell: the share of its 8x8 sub-points inside the disk / near the segment
    for (int y = -h; y <= h; y++)
        for (int x = -h; x <= h; x++)
            for (int b = 0; b < sub; b++)
                for (int a = 0; a < sub; a++)
                {
                    const double px = x + (a + 0.5) / sub - 0.5, py = y + (b + 0.5) / sub - 0.5;
                    bool in;
                    if (c.kind == C_DEFOCUS) in = px * px + py * py <= r * r;
                    else
                    {
                        const double along = px * std::cos(phi) + py * std::sin(phi), across = -px * std::sin(phi) + py * std::cos(phi);
                        in = std::abs(along) <= r && std::abs(across) <= 0.5;  // a segment one hi-res pixel wide
                    }
                    if (in) k.at<double>(y + h, x + h) += 1;
                }
    return k / sum(k)[0];
}

//! the rest of a trial once the pose and the corner (i, j) are drawn: the corner and its true edge
//! directions, gray levels, the render of the patch around it, noise, quantisation, initial corner;
//! false when the pose is outside the protocol (shear, image border). cond: the robustness study's
//! condition applied to the render (light, optics) and to the 8-bit image (clipping, JPEG).
bool finishTrial(RNG& rng, const Camera& cam, const Mat& rvec, const Mat& tvec, Size board, int i, int j, bool lCorner,
                 double psf, double noise, Trial& tr, const Condition* cond = 0)
{
    const int ni = board.width - 1;
    // the corner and the true edge directions: images of the board axes through the corner
    // (for an L-corner, towards the inside of the square)
    const double sx = lCorner && i == 1 ? -0.01 : 0.01, sy = lCorner && j == 1 ? -0.01 : 0.01;
    std::vector<Point3d> obj = {Point3d(i * kSquare, j * kSquare, 0), Point3d(i * kSquare + sx, j * kSquare, 0),
                                Point3d(i * kSquare, j * kSquare + sy, 0)};
    std::vector<Point2d> img;
    if (cam.fisheye) fisheye::projectPoints(obj, img, rvec, tvec, cam.K, cam.dist);
    else projectPoints(obj, rvec, tvec, cam.K, cam.dist, img);
    Vec2d c(img[0].x, img[0].y);
    if (!lCorner)
    {
        Mat corners;  // inner corners: the renderer's own projection
        projectChessboardCorners(corners, cam.K, cam.dist, rvec, tvec, board, kSquare, cam.fisheye);
        c = corners.at<Vec2d>((j - 1) * ni + (i - 1));
    }
    tr.alpha = std::atan2(img[1].y - img[0].y, img[1].x - img[0].x);
    tr.beta = std::atan2(img[2].y - img[0].y, img[2].x - img[0].x);
    if (lCorner)
    {
        // the wedge {chi(alpha) > 0, chi(beta) > 0} is the square: each edge turned by pi when
        // the other edge's direction is on its negative side; the wedge is dark
        const Point2d d1 = img[1] - img[0], d2 = img[2] - img[0];
        if (d2.x * std::sin(tr.alpha) - d2.y * std::cos(tr.alpha) < 0) tr.alpha += CV_PI;
        if (d1.x * std::sin(tr.beta) - d1.y * std::cos(tr.beta) < 0) tr.beta += CV_PI;
    }
    tr.lCorner = lCorner;
    double shear = std::abs(std::remainder(tr.beta - tr.alpha, CV_PI));
    if (shear < CV_PI / 6) return false;  // keep the protocol within the module's documented 30..150 degrees
    tr.gMax = rng.uniform(191.0, 255.0); tr.gMin = rng.uniform(0.0, 63.0);
    const int kind = cond ? cond->kind : (int)C_IDEAL;
    // overexposed: the bright level past 255 by the share of the visible contrast
    if (kind == C_CLIP) tr.gMax = 255 + cond->amount * (255 - tr.gMin);
    const int half = 24;
    tr.origin = Point(cvRound(c[0]) - half, cvRound(c[1]) - half);
    if (tr.origin.x < 0 || tr.origin.y < 0 || tr.origin.x + 2 * half + 1 > cam.size.width ||
        tr.origin.y + 2 * half + 1 > cam.size.height) return false;
    Mat f;
    const char* ss = std::getenv("SUBPIX_BENCH_SUPERSAMPLE");  // diagnostic switch
    const Rect roi(tr.origin, Size(2 * half + 1, 2 * half + 1));
    if (kind == C_DEFOCUS || kind == C_MOTION)
    {
        // at kHiRes x the resolution (pixel k of the image covers hi-res pixels kHiRes k ..
        // kHiRes k + kHiRes - 1, centre kHiRes k + (kHiRes - 1)/2), blurred by the PSF, then
        // averaged over each pixel's kHiRes x kHiRes hi-res pixels
        Mat Kh = cam.K.clone();
        Kh.rowRange(0, 2) *= kHiRes;
        Kh.at<double>(0, 2) += 0.5 * (kHiRes - 1); Kh.at<double>(1, 2) += 0.5 * (kHiRes - 1);
        Mat fh;
        renderChessboard(fh, Rect(roi.x * kHiRes, roi.y * kHiRes, roi.width * kHiRes, roi.height * kHiRes), Kh, cam.dist,
                         rvec, tvec, board, kSquare, tr.gMin, tr.gMax, psf * kHiRes, 4, cam.fisheye);
        filter2D(fh, fh, -1, hiResPsf(*cond, rng.uniform(0.0, CV_PI)), Point(-1, -1), 0, BORDER_REFLECT);
        resize(fh, f, roi.size(), 0, 0, INTER_AREA);
    }
    else
        renderChessboard(f, roi, cam.K, cam.dist, rvec, tvec, board, kSquare, tr.gMin, tr.gMax, psf, ss ? std::atoi(ss) : 16, cam.fisheye);
    if (kind == C_RAMP || kind == C_FALLOFF)
    {
        // through the corner in a random direction: additive, amount x the contrast per 31 px, or
        // multiplicative, the gray level x (1 + amount per 31 px); then the levels mapped affinely
        // (the ramp's share of the contrast unchanged) into 0..255 where they left it
        const double phi = rng.uniform(0.0, 2 * CV_PI), cx = c[0] - tr.origin.x, cy = c[1] - tr.origin.y;
        double lo = 1e30, hi = -1e30;
        for (int y = 0; y < f.rows; y++)
            for (int x = 0; x < f.cols; x++)
            {
                const double t = ((x - cx) * std::cos(phi) + (y - cy) * std::sin(phi)) / 31.0;
                float& g = f.at<float>(y, x);
                g = kind == C_RAMP ? (float)(g + cond->amount * (tr.gMax - tr.gMin) * t) : (float)(g * (1 + cond->amount * t));
                lo = std::min(lo, (double)g); hi = std::max(hi, (double)g);
            }
        const double scale = std::min(1.0, 255.0 / (hi - lo)), shift = std::max(0.0, -lo * scale) - std::max(0.0, hi * scale - 255.0);
        f.convertTo(f, CV_32F, scale, shift);
        tr.gMin = tr.gMin * scale + shift; tr.gMax = tr.gMax * scale + shift;  // the levels at the corner
    }
    Mat n(f.size(), CV_32F);
    rng.fill(n, RNG::NORMAL, 0, noise);
    f += n;
    f.convertTo(tr.image, CV_8U);
    if (kind == C_JPEG)
    {
        std::vector<uchar> buf;
        imencode(".jpg", tr.image, buf, {IMWRITE_JPEG_QUALITY, (int)cond->amount});
        tr.image = imdecode(buf, IMREAD_GRAYSCALE);
    }
    tr.truth = Point2d(c[0] - tr.origin.x, c[1] - tr.origin.y);
    tr.init = tr.truth + Point2d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
    // the camera of the patch: the principal point moved by the patch's origin
    tr.K = cam.K.clone();
    tr.K.at<double>(0, 2) -= tr.origin.x; tr.K.at<double>(1, 2) -= tr.origin.y;
    tr.dist = cam.dist; tr.fisheye = cam.fisheye;
    return true;
}

//! One trial: random pose and gray levels from Table 1, one random inner corner rendered exactly
//! (supersampled, PSF, pixel-integrated), noise, 8-bit quantisation, initial corner = truth + U(-1,1).
Trial makeTrial(RNG& rng, double psf, double noise, const Mat& dist, const Vec3d* fixedT = 0, bool lCorner = false,
                const Condition* cond = 0)
{
    // L-corners: one square of the same size (1x1 board: dark on a bright ground), one of its 4 corners
    const Size board = lCorner ? Size(1, 1) : kBoardSquares;
    const Camera cam = paperCamera(dist);
    for (;;)
    {
        const double yaw = rng.uniform(-CV_PI / 4, CV_PI / 4), pitch = rng.uniform(-CV_PI / 4, CV_PI / 4);
        const double roll = rng.uniform(-CV_PI / 4, CV_PI / 4);
        Vec3d tc = fixedT ? *fixedT : Vec3d(rng.uniform(-40.0, 40.0), rng.uniform(-30.0, 30.0), rng.uniform(950.0, 1050.0));
        const Matx33d R = eulerToR(yaw, pitch, roll);
        // t places the board centre; the renderer's board frame starts at the board's corner
        const Vec3d centre(board.width * kSquare / 2, board.height * kSquare / 2, 0);
        const Vec3d t = tc - R * centre;
        Mat rvec; Rodrigues(Mat(R), rvec);
        const Mat tvec = (Mat_<double>(3, 1) << t[0], t[1], t[2]);
        const int ni = board.width - 1, nj = board.height - 1;
        const int i = lCorner ? rng.uniform(0, 2) : rng.uniform(1, ni + 1), j = lCorner ? rng.uniform(0, 2) : rng.uniform(1, nj + 1);
        Trial tr;
        if (finishTrial(rng, cam, rvec, tvec, board, i, j, lCorner, psf, noise, tr, cond)) return tr;
    }
}

// ---- the fisheye sweep's lens: cv::fisheye, f = 2000 px, a 180-degree field (image circle of
// radius 3190 px on a 6400 x 6400 sensor); theta_d = theta (1 + k1 theta^2 + ... + k4 theta^8)
const double kFisheyeF = 2000, kFisheyeK[4] = {0.02, -0.004, 0.0005, -0.00003};
const double kFisheyeDistance = 700;  // mm from the camera to the board centre (57 px squares facing it)

Camera fisheyeCamera()
{
    Camera c;
    c.K = (Mat_<double>(3, 3) << kFisheyeF, 0, 3200, 0, kFisheyeF, 3200, 0, 0, 1);
    c.dist = (Mat_<double>(1, 4) << kFisheyeK[0], kFisheyeK[1], kFisheyeK[2], kFisheyeK[3]);
    c.fisheye = true;
    c.size = Size(6400, 6400);
    return c;
}

//! a fisheye trial: the board centre at field angle theta (random azimuth), facing the camera and
//! then turned by the protocol's yaw, pitch and roll (+-45 degrees)
Trial makeFisheyeTrial(RNG& rng, double psf, double noise, double theta)
{
    const Camera cam = fisheyeCamera();
    for (;;)
    {
        const double phi = rng.uniform(0.0, 2 * CV_PI);
        const double yaw = rng.uniform(-CV_PI / 4, CV_PI / 4), pitch = rng.uniform(-CV_PI / 4, CV_PI / 4);
        const double roll = rng.uniform(-CV_PI / 4, CV_PI / 4);
        const Vec3d d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
        // facing: the board's z axis along the ray d (its x axis in the plane of d and the camera's x)
        Vec3d e1 = Vec3d(1, 0, 0) - d[0] * d;
        e1 *= 1.0 / norm(e1);
        const Vec3d e2 = d.cross(e1);
        const Matx33d F(e1[0], e2[0], d[0], e1[1], e2[1], d[1], e1[2], e2[2], d[2]);
        const Matx33d R = F * eulerToR(yaw, pitch, roll);
        const Vec3d centre(kBoardSquares.width * kSquare / 2, kBoardSquares.height * kSquare / 2, 0);
        const Vec3d t = kFisheyeDistance * d - R * centre;
        Mat rvec; Rodrigues(Mat(R), rvec);
        const Mat tvec = (Mat_<double>(3, 1) << t[0], t[1], t[2]);
        const int i = rng.uniform(1, kBoardSquares.width), j = rng.uniform(1, kBoardSquares.height);
        Trial tr;
        if (finishTrial(rng, cam, rvec, tvec, kBoardSquares, i, j, false, psf, noise, tr)) return tr;
    }
}

//! Cramér–Rao bound of the radial position error (sqrt of trace of the 2x2 block of F^-1), exact
//! model with pixel integration, all 7 parameters unknown (9 with the two edge curvatures, at
//! curvature 0; 11 with the slopes of the illumination planes, at slope 0), noise variance noise^2 + 1/12.
double crlb(const Trial& tr, double psf, double noise, bool curved = false, int win = kWin, bool planes = false)
{
    const Point c(cvRound(tr.init.x), cvRound(tr.init.y));
    subpix::CornerModel f;
    // X: the quadrant ccw from alpha to beta is dark, lambda = (gMax - gMin)/2; L: the wedge is dark
    const double gain = tr.lCorner ? 0.5 * (tr.gMin - tr.gMax) : 0.5 * (tr.gMax - tr.gMin);
    double p[subpix::NPARAMS] = {tr.truth.x - c.x, tr.truth.y - c.y, tr.alpha, tr.beta, std::max(psf, 0.05), 0, 0,
                                 gain, 0.5 * (tr.gMax + tr.gMin)};
    if (!f.set(CORNER_MODEL_EXACT, p, 1.203, tr.lCorner ? CORNER_TYPE_L : CORNER_TYPE_X)) return 0;
    subpix::PixelQuadrature q; q.set(4);
    // the paper's 7 parameters (straight edges): x, y, alpha, beta, sigma, gain, offset (+ curvatures)
    int idx[11] = {subpix::P_X, subpix::P_Y, subpix::P_ALPHA, subpix::P_BETA, subpix::P_SIGMA, subpix::P_GAIN,
                   subpix::P_OFFSET, subpix::P_CURV_A, subpix::P_CURV_B};
    int np = curved ? 9 : 7;
    if (planes)
        for (int k : {subpix::P_OFFSET_U, subpix::P_OFFSET_V, subpix::P_GAIN_U, subpix::P_GAIN_V}) idx[np++] = k;
    Eigen::MatrixXd F = Eigen::MatrixXd::Zero(np, np);
    Eigen::VectorXd J(np);
    double Jall[subpix::NPARAMS];
    for (int v = -win; v <= win; v++)
        for (int u = -win; u <= win; u++)
        {
            subpix::modelAt(f, q, u, v, Jall);
            for (int i = 0; i < np; i++) J[i] = Jall[idx[i]];
            F += J * J.transpose();
        }
    F /= noise * noise + 1.0 / 12;
    const Eigen::MatrixXd Fi = F.inverse();
    return std::sqrt(Fi(0, 0) + Fi(1, 1));
}

//! the methods of every study, then (M_LENS, the lens studies only) the default call given the lens
enum Method { M_CORNERSUBPIX = 0, M_EXACT, M_TANH, M_CURVED, M_COUNT, M_LENS = M_COUNT, M_WITH_LENS };
const char* kMethodName[M_WITH_LENS] = {"cv::cornerSubPix", "cornerSubPixModel EXACT", "cornerSubPixModel TANH",
                                        "EXACT + curvedEdges", "cornerSubPixModel + lens"};

const TermCriteria kCrit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);

//! refines tr.init with cornerSubPixModelEx and the given parameters; false when it reports a failure
bool refineWith(const Trial& tr, const CornerModelParams& prm, Point2d& out)
{
    std::vector<Point2f> c(1, Point2f((float)tr.init.x, (float)tr.init.y));
    Mat res;
    cornerSubPixModelEx(tr.image, c, Size(kWin, kWin), Size(-1, -1), kCrit, res, prm);
    out = Point2d(c[0].x, c[0].y);
    return res.at<double>(0, CORNER_COL_STATUS) < CORNER_FAILED;
}

//! refines tr.init with a method; false when the method reports a failure
bool refine(Method m, const Trial& tr, Point2d& out, bool threads = false)
{
    std::vector<Point2f> c(1, Point2f((float)tr.init.x, (float)tr.init.y));
    bool ok = true;
    if (m == M_CORNERSUBPIX)
        cornerSubPix(tr.image, c, Size(kWin, kWin), Size(-1, -1), kCrit);
    else
    {
        CornerModelParams prm;
        prm.model = m == M_TANH ? CORNER_MODEL_TANH : CORNER_MODEL_EXACT;
        prm.curvedEdges = m == M_CURVED;
        prm.useThreads = threads;
        if (m == M_LENS) { prm.cameraMatrix = tr.K; prm.distCoeffs = tr.dist; prm.fisheye = tr.fisheye; }
        if (const char* q = std::getenv("SUBPIX_BENCH_QUADRATURE")) prm.pixelQuadrature = std::atoi(q);  // diagnostic switch
        Mat res;
        cornerSubPixModelEx(tr.image, c, Size(kWin, kWin), Size(-1, -1), kCrit, res, prm);
        ok = res.at<double>(0, CORNER_COL_STATUS) < CORNER_FAILED;
        if (!ok && std::getenv("SUBPIX_BENCH_VERBOSE")) std::cerr << "status " << res.row(0) << "\n";
        if (std::getenv("SUBPIX_BENCH_ITERS")) std::cerr << "iters " << m << " " << res.at<double>(0, CORNER_COL_ITERATIONS) << "\n";
    }
    out = Point2d(c[0].x, c[0].y);
    return ok;
}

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
            if (!ok || e > 0.5) { st[m].failures++; if (std::getenv("SUBPIX_BENCH_VERBOSE")) std::cerr << "fail " << kMethodName[m] << " ok=" << ok << " err=" << e << "\n"; }
            else st[m].err.push_back(e);
        }
    }
    crlbRms = std::sqrt(c2 / trials);
    if (crlbCurvedRms) *crlbCurvedRms = std::sqrt(cc2 / trials);
}

//! the paper's camera with distortion dist (board centre at *t, or random)
void runCell(RNG& rng, int trials, double psf, double noise, const Mat& dist, const Vec3d* t, Stats* st, double& crlbRms,
             double* crlbCurvedRms = 0, int methods = M_COUNT)
{
    runTrials(trials, psf, noise, methods, [&]() { return makeTrial(rng, psf, noise, dist, t); }, st, crlbRms, crlbCurvedRms);
}

std::string header(const std::string& title, const std::string& cmd)
{
    std::ostringstream o;
    o << "### " << title << "\n\nRegenerate: `" << cmd << "`\n\n";
    return o.str();
}

std::string accuracy(int trials)
{
    const double psfs[] = {0.5, 1, 1.5, 2, 2.5, 3};
    const double noises[] = {2, 5, 10, 20};
    std::ostringstream o;
    o << header("Accuracy vs the Cramér–Rao bound (paper Sec. 4.1 protocol)", "subpix_bench accuracy --trials " + std::to_string(trials));
    o << "Pinhole f = 7000 px, principal point (1296, 972), 2592×1944, 10×8 board of 20 mm squares, poses and gray levels "
         "from Table 1 (shear limited to 30°..150°), rendered exactly (16×16 supersampling, Gaussian PSF σ_f, pixel "
         "integration), Gaussian noise σ_n in gray levels (the paper's \"σ_n = 0.2\" has no unit), 8-bit quantisation; "
         "window 31×31, initial corner = truth + U(−1, 1) px, " << trials << " trials per cell, the same images for every method; "
         "cornerSubPix with eps 1e-4 and 100 iterations. RMS and p95 of the radial error in px (failures, error > 0.5 px or "
         "a reported failure, are counted and left out); CRLB: exact model with pixel integration, all 7 parameters unknown, "
         "noise variance σ_n² + 1/12; ratio = RMS / CRLB.\n\n";
    o << "| σ_f | σ_n | CRLB | " ;
    for (int m = 0; m < M_COUNT; m++) o << kMethodName[m] << " RMS | p95 | ×CRLB | fail | ";
    o << "\n|---|---|---|";
    for (int m = 0; m < M_COUNT; m++) o << "---|---|---|---|";
    o << "\n";
    RNG rng(20181101);
    for (double psf : psfs)
        for (double noise : noises)
        {
            Stats st[M_COUNT]; double cr;
            runCell(rng, trials, psf, noise, Mat(), 0, st, cr);
            char buf[128];
            snprintf(buf, sizeof(buf), "| %.1f | %.0f | %.4f | ", psf, noise, cr);
            o << buf;
            for (int m = 0; m < M_COUNT; m++)
            {
                snprintf(buf, sizeof(buf), "%.4f | %.4f | %.2f | %d | ", st[m].rms(), st[m].p95(), st[m].rms() / cr, st[m].failures);
                o << buf;
            }
            o << "\n";
            std::cerr << "." << std::flush;
        }
    std::cerr << "\n";
    return o.str();
}

//! the robustness study: the Sec. 4.1 protocol (sigma_f 1.5, sigma_n 5, 31x31) under uneven light,
//! clipping, compression and other PSFs
std::string robustness(int trials)
{
    const double psf = 1.5, noise = 5;
    const Condition conds[] = {{"ideal corner", C_IDEAL, 0},
                               {"additive ramp 5 % / 31 px", C_RAMP, 0.05}, {"additive ramp 10 % / 31 px", C_RAMP, 0.10},
                               {"additive ramp 30 % / 31 px", C_RAMP, 0.30}, {"falloff 10 % / 31 px", C_FALLOFF, 0.10},
                               {"falloff 20 % / 31 px", C_FALLOFF, 0.20}, {"clipped, bright 25 % over", C_CLIP, 0.25},
                               {"clipped, bright 50 % over", C_CLIP, 0.50}, {"JPEG quality 75", C_JPEG, 75},
                               {"JPEG quality 50", C_JPEG, 50}, {"defocus, disk r = 2 px", C_DEFOCUS, 2},
                               {"motion blur, 3 px line", C_MOTION, 3}};
    struct Variant { const char* name; int light; bool censor; };
    const Variant vars[] = {{"cornerSubPixModel (default)", CORNER_LIGHT_AUTO, true},
                            {"CORNER_LIGHT_UNIFORM, no censoring (the paper's model)", CORNER_LIGHT_UNIFORM, false},
                            {"CORNER_LIGHT_PLANES", CORNER_LIGHT_PLANES, true}};
    const int NV = 3;
    std::ostringstream o;
    o << header("Robustness: uneven light, clipping, compression, other PSFs", "subpix_bench robustness --trials " + std::to_string(trials));
    o << "The Sec. 4.1 protocol of accuracy.md (poses and gray levels of Table 1, σ_f = 1.5 px, σ_n = 5, window 31×31, initial "
         "corner = truth ± U(−1, 1) px, " << trials << " trials per row, the same images for every method) with one condition "
         "each. Ramp: an additive plane through the corner in a random direction, the given share of the contrast "
         "(bright − dark) per 31 px; falloff: the gray levels × (1 + share · t / 31 px) (vignetting); both with the levels then mapped "
         "affinely into 0..255 where they left it. Clipped: the bright level past 255 by the share of the visible contrast "
         "(255 − dark). JPEG: cv::imencode at that quality. Defocus: a uniform disk instead of the Gaussian PSF (σ_f = 1.5 px "
         "Gaussian on top), motion: a 3 px segment in a random direction (same Gaussian on top), both rendered at 4× the "
         "resolution, blurred and pixel-integrated (the corner of a point-symmetric PSF stays the geometric corner). "
         "CRLB: the ideal corner's bound (7 parameters, accuracy.md); CRLB 11: the bound with the four slopes of the "
         "illumination planes also unknown (the price of not knowing the light). RMS of the radial error in px over the "
         "trials without failure (error > 0.5 px or a reported failure), ratio = RMS / CRLB.\n\n";
    o << "| condition | CRLB | CRLB 11 | cv::cornerSubPix RMS | ×CRLB | fail | ";
    for (int v = 0; v < NV; v++) o << vars[v].name << " RMS | ×CRLB | fail | ";
    o << "\n|---|---|---|---|---|---|";
    for (int v = 0; v < NV; v++) o << "---|---|---|";
    o << "\n";
    RNG rng(20181102);
    for (const Condition& cond : conds)
    {
        Stats sc, sv[NV];
        double c2 = 0, c11 = 0;
        for (int k = 0; k < trials; k++)
        {
            const Trial tr = makeTrial(rng, psf, noise, Mat(), 0, false, &cond);
            const double b = crlb(tr, psf, noise), b11 = crlb(tr, psf, noise, false, kWin, true);
            c2 += b * b; c11 += b11 * b11;
            auto score = [&](Stats& st, bool ok, Point2d r) {
                const double e = std::hypot(r.x - tr.truth.x, r.y - tr.truth.y);
                if (!ok || e > 0.5) st.failures++; else st.err.push_back(e);
            };
            Point2d r;
            score(sc, refine(M_CORNERSUBPIX, tr, r), r);
            for (int v = 0; v < NV; v++)
            {
                CornerModelParams prm;
                prm.illumination = vars[v].light;
                prm.censorClipped = vars[v].censor;
                score(sv[v], refineWith(tr, prm, r), r);
            }
        }
        const double cr = std::sqrt(c2 / trials), cr11 = std::sqrt(c11 / trials);
        o << format("| %s | %.4f | %.4f | %.4f | %.2f | %d | ", cond.name, cr, cr11, sc.rms(), sc.rms() / cr, sc.failures);
        for (int v = 0; v < NV; v++) o << format("%.4f | %.2f | %d | ", sv[v].rms(), sv[v].rms() / cr, sv[v].failures);
        o << "\n";
        std::cerr << "." << std::flush;
    }
    std::cerr << "\n";
    return o.str();
}

//! one row of a lens sweep: the methods' RMS and failures, the lens fit against CRLB 7 and the curved fit against CRLB 9
std::string lensRow(const std::string& label, const Stats* st, double cr, double cr9)
{
    char buf[128];
    snprintf(buf, sizeof(buf), "| %s | %.4f | %.4f | ", label.c_str(), cr, cr9);
    std::string o = buf;
    for (int m = 0; m < M_WITH_LENS; m++)
    {
        snprintf(buf, sizeof(buf), "%.4f | %d | ", st[m].rms(), st[m].failures);
        o += buf;
    }
    snprintf(buf, sizeof(buf), "%.2f | %.2f |\n", st[M_CURVED].rms() / cr9, st[M_LENS].rms() / cr);
    return o + buf;
}

std::string lensHeader(const char* first)
{
    std::string o = std::string("| ") + first + " | CRLB 7 | CRLB 9 | ";
    for (int m = 0; m < M_WITH_LENS; m++) o += std::string(kMethodName[m]) + " RMS | fail | ";
    o += "curvedEdges ÷ CRLB 9 | lens ÷ CRLB 7 |\n|---|---|---|";
    for (int m = 0; m < M_WITH_LENS; m++) o += "---|---|";
    return o + "---|---|\n";
}

std::string distortion(int trials)
{
    std::ostringstream o;
    o << header("Radial distortion sweep (paper Fig. 9)", "subpix_bench distortion --trials " + std::to_string(trials));
    o << "σ_f = 1.5, σ_n = 2 gray levels, board centre at t = (115, 80, 1000) mm, other settings as above; k1 from −5 to 5 "
         "(first-order radial distortion on normalised coordinates). RMS radial error in px over " << trials << " trials. "
         "CRLB 7: straight edges at the true tangent directions (it ignores the curvature of the distorted edges); "
         "CRLB 9: the two edge curvatures also unknown, the bound of any unbiased estimator from the window that does "
         "not know the distortion (EXACT + curvedEdges fits those 9 parameters). \"+ lens\": the default call given "
         "the lens (CornerModelParams::cameraMatrix and distCoeffs), which fits straight edges in the straightened frame: "
         "its bound is CRLB 7.\n\n";
    o << lensHeader("k1");
    RNG rng(9);
    const Vec3d t(115, 80, 1000);
    for (int k1 = -5; k1 <= 5; k1++)
    {
        const Mat dist = (Mat_<double>(1, 5) << k1, 0, 0, 0, 0);
        Stats st[M_WITH_LENS]; double cr, cr9;
        runCell(rng, trials, 1.5, 2, dist, &t, st, cr, &cr9, M_WITH_LENS);
        o << lensRow(std::to_string(k1), st, cr, cr9);
        std::cerr << "." << std::flush;
    }
    std::cerr << "\n";
    return o.str();
}

std::string fisheyeSweep(int trials)
{
    std::ostringstream o;
    o << header("Fisheye sweep (cv::fisheye lens, field angle of the corner)", "subpix_bench fisheye --trials " + std::to_string(trials));
    o << "A 180° lens of cv::fisheye's model: f = " << kFisheyeF << " px, k = (" << kFisheyeK[0] << ", " << kFisheyeK[1] << ", "
      << kFisheyeK[2] << ", " << kFisheyeK[3] << "), the image circle of radius 3190 px. The 10×8 board of 20 mm squares "
         "with its centre " << kFisheyeDistance << " mm away at field angle θ (random azimuth), facing the camera and turned "
         "by the protocol's yaw, pitch and roll (±45°); σ_f = 1.5, σ_n = 2 gray levels, window 31×31, other settings as "
         "above (16×16 supersampled renders through the lens, " << trials << " trials per row). CRLB 7 and 9 as in the "
         "distortion sweep; \"+ lens\": the default call given the lens (CornerModelParams::fisheye).\n\n";
    o << lensHeader("θ (°)");
    RNG rng(180);
    for (int deg : {0, 20, 40, 60, 70, 80})
    {
        Stats st[M_WITH_LENS]; double cr, cr9;
        const double theta = deg * CV_PI / 180;
        runTrials(trials, 1.5, 2, M_WITH_LENS, [&]() { return makeFisheyeTrial(rng, 1.5, 2, theta); }, st, cr, &cr9);
        o << lensRow(std::to_string(deg), st, cr, cr9);
        std::cerr << "." << std::flush;
    }
    std::cerr << "\n";
    return o.str();
}

double medianOf(std::vector<double> v) { std::sort(v.begin(), v.end()); return v[v.size() / 2]; }

// ---- corners that are not X-corners: the L-corner protocol and general features on photos
std::string lcorners(int trials)
{
    std::ostringstream o;
    o << header("L-corners: accuracy vs the L-model's Cramér–Rao bound", "subpix_bench lcorner --trials " + std::to_string(trials));
    o << "The protocol above with a single 20 mm square (one dark square on a bright ground, a 1×1 board) and one of its "
         "four corners per trial: same camera, poses, gray levels, renders (16×16 supersampling, PSF σ_f, pixel integration), "
         "noise and 8-bit quantisation, initial corner = truth + U(−1, 1) px, " << trials << " trials per cell, windows "
         "11×11 (winSize 5) and 31×31 (winSize 15). CRLB: the exact L-model (2Φ₂(h, k; ρ) − 1) with pixel integration, 7 "
         "parameters unknown, noise variance σ_n² + 1/12, over the same window. cornerSubPixModel is the default call "
         "(CORNER_TYPE_AUTO); \"as L\" counts the trials it fitted with the L-model, \"grad\" those it handed to the "
         "gradient fallback. Failures: error > 0.5 px or a reported failure, left out of the RMS.\n\n";
    o << "\"fail at CRLB\" is the number of failures an unbiased estimator at the bound would have: "
         "trials × exp(−0.5² / CRLB²) for an isotropic Gaussian error of RMS CRLB.\n\n";
    o << "| win | σ_f | σ_n | CRLB | fail at CRLB | cv::cornerSubPix RMS | ×CRLB | fail | cornerSubPixModel RMS | p95 | ×CRLB | fail | as L | grad |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    RNG rng(20260102);
    for (int win : {5, 15})
        for (double psf : {0.5, 1.0, 1.5, 2.0, 3.0})
            for (double noise : {2.0, 5.0, 10.0, 20.0})
            {
                Stats sg, sm;
                double c2 = 0;
                int asL = 0, grad = 0;
                for (int k = 0; k < trials; k++)
                {
                    const Trial tr = makeTrial(rng, psf, noise, Mat(), 0, true);
                    const double b = crlb(tr, psf, noise, false, win);
                    c2 += b * b;
                    std::vector<Point2f> c(1, Point2f((float)tr.init.x, (float)tr.init.y)), g = c;
                    cornerSubPix(tr.image, g, Size(win, win), Size(-1, -1), kCrit);
                    Mat res;
                    cornerSubPixModelEx(tr.image, c, Size(win, win), Size(-1, -1), kCrit, res);
                    const int st = (int)res.at<double>(0, CORNER_COL_STATUS), type = (int)res.at<double>(0, CORNER_COL_TYPE);
                    asL += type == CORNER_TYPE_L; grad += st == CORNER_GRADIENT;
                    const double eg = std::hypot(g[0].x - tr.truth.x, g[0].y - tr.truth.y);
                    const double em = std::hypot(c[0].x - tr.truth.x, c[0].y - tr.truth.y);
                    if (eg > 0.5) sg.failures++; else sg.err.push_back(eg);
                    if (st >= CORNER_FAILED || em > 0.5) sm.failures++; else sm.err.push_back(em);
                }
                const double cr = std::sqrt(c2 / trials);
                char buf[256];
                snprintf(buf, sizeof(buf), "| %d | %.1f | %.0f | %.4f | %.1f | %.4f | %.2f | %d | %.4f | %.4f | %.2f | %d | %d | %d |\n",
                         win, psf, noise, cr, trials * std::exp(-0.25 / (cr * cr)), sg.rms(), sg.rms() / cr, sg.failures,
                         sm.rms(), sm.p95(), sm.rms() / cr, sm.failures, asL, grad);
                o << buf;
                std::cerr << "." << std::flush;
            }
    std::cerr << "\n";
    return o.str();
}

std::string features(const std::string& dataDir)
{
    std::ostringstream o;
    o << header("General corners on photos (goodFeaturesToTrack, as before optical flow)", "subpix_bench features --data <opencv>/samples/data");
    o << "goodFeaturesToTrack(gray, 200, 0.01, 10) on OpenCV's sample photos, then cv::cornerSubPix and the default "
         "cornerSubPixModel with the same corners, window and criteria (eps 1e-4, 100 iterations). No ground truth: the "
         "table says what each does. \"moved\": corners whose position changed by more than 1e-3 px; X / L / grad: "
         "corners the model refined as X-corners, as L-corners, or by the gradient fallback (exactly cv::cornerSubPix's "
         "point); kept: failure statuses (input kept), of which \"moved by cSP\" are corners cv::cornerSubPix moved.\n\n";
    o << "| photo | win | corners | cornerSubPix moved | median / max shift | model refined | X | L | grad | kept | kept, moved by cSP | model median / max shift |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const char* name : {"building.jpg", "blox.jpg", "pic3.png", "home.jpg"})
    {
        const Mat gray = imread(dataDir + "/" + name, IMREAD_GRAYSCALE);
        if (gray.empty()) { std::cerr << "cannot read " << dataDir << "/" << name << "\n"; continue; }
        std::vector<Point2f> c0;
        goodFeaturesToTrack(gray, c0, 200, 0.01, 10);
        for (int win : {5, 10})
        {
            std::vector<Point2f> g = c0, m = c0;
            cornerSubPix(gray, g, Size(win, win), Size(-1, -1), kCrit);
            Mat res;
            cornerSubPixModelEx(gray, m, Size(win, win), Size(-1, -1), kCrit, res);
            int moved = 0, nx = 0, nl = 0, ng = 0, kept = 0, keptFar = 0;
            std::vector<double> sg, sm;
            for (size_t i = 0; i < c0.size(); i++)
            {
                const double dg = cv::norm(g[i] - c0[i]), dm = cv::norm(m[i] - c0[i]);
                if (dg > 1e-3) { moved++; sg.push_back(dg); }
                const int st = (int)res.at<double>((int)i, CORNER_COL_STATUS), type = (int)res.at<double>((int)i, CORNER_COL_TYPE);
                if (st >= CORNER_FAILED) { kept++; keptFar += dg > 1e-3; continue; }
                sm.push_back(dm);
                nx += type == CORNER_TYPE_X; nl += type == CORNER_TYPE_L; ng += type == CORNER_TYPE_GRADIENT;
            }
            const auto mm = [](std::vector<double> v) {
                if (v.empty()) return std::string("–");
                std::sort(v.begin(), v.end());
                return format("%.2f / %.2f", v[v.size() / 2], v.back());
            };
            const int n = (int)c0.size();
            o << "| " << name << " | " << win << " | " << n << " | " << moved << " | " << mm(sg) << " | " << (n - kept) << " | "
              << nx << " | " << nl << " | " << ng << " | " << kept << " | " << keptFar << " | " << mm(sm) << " |\n";
        }
    }
    return o.str();
}

using subpix_scenes::BoardScene;
using subpix_scenes::boardScene;

double rmsError(const std::vector<Point2f>& a, const std::vector<Point2f>& truth, Point2f shift = Point2f())
{
    double s = 0;
    for (size_t i = 0; i < a.size(); i++) { const Point2f d = a[i] + shift - truth[i]; s += d.dot(d); }
    return std::sqrt(s / std::max<size_t>(1, a.size()));
}

//! time of one kernel pass (model values, Jacobian and normal equations) over all pixels of a
//! (2 win + 1)^2 window, a corner of sigma 1.5 at its centre with edges 60 degrees and 150 degrees
//! (the median of 21 repetitions of 200 passes)
double kernelPassMicros(int win, int model)
{
    std::vector<float> u, v, g;
    for (int j = -win; j <= win; j++)
        for (int i = -win; i <= win; i++) { u.push_back((float)i); v.push_back((float)j); g.push_back(125.f + (i * j > 0 ? 90.f : -90.f)); }
    double p[subpix::NPARAMS] = {0.3, -0.2, CV_PI / 3, 5 * CV_PI / 6, 1.5, 0, 0, 90, 125};
    subpix::CornerModel f;
    f.set(model, p, 1.203);
    subpix::BatchWorkspace ws;
    const subpix::KernelScratch sc = ws.get((int)u.size());
    subpix::NormalSums sums;
    const subpix::ModelKernel& k = subpix::modelKernel();
    std::vector<double> reps;
    for (int r = 0; r < 21; r++)
    {
        const auto t0 = std::chrono::steady_clock::now();
        for (int q = 0; q < 200; q++) k.normalEquations(f, u.data(), v.data(), g.data(), (int)u.size(), subpix::P_CURV_A, false, sums, sc);
        reps.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / 200);
    }
    return medianOf(reps);
}

//! the window-size table: one call on a 300-corner board per method, single thread, median of
//! 9 alternating runs; time per corner and RMS error
std::string windowSpeed()
{
    std::ostringstream o;
    o << "\nWindow sizes callers pass (OpenCV's calibrate.py 5, stereo_calib 11, lkdemo 10): one call on all corners of a "
         "20×15-corner board (64 px squares, mild perspective, σ_f = 1.5, σ_n = 5, 8 bit, initial corners truth + U(−1, 1) px), "
         "single thread, eps 1e-4 and 100 iterations, time per corner = median of 9 runs alternating between the methods (3 for find4QuadCornerSubpix); "
         "RMS error against the exact corners (find4QuadCornerSubpix shifted by −0.5 px to OpenCV's pixel-centre convention; "
         "its region is winSize).\n\n"
         "| winSize | window | cv::cornerSubPix µs | cornerSubPixModel µs | ratio | find4QuadCornerSubpix µs | "
         "cornerSubPix RMS px | model RMS px | find4Quad RMS px | model failures |\n|---|---|---|---|---|---|---|---|---|---|\n";
    const int prevThreads = getNumThreads();
    setNumThreads(1);
    RNG rng(300);
    const BoardScene b = boardScene(Size(20, 15), 64, 1.5, 5, rng);
    const int n = (int)b.init.size();
    struct Passes { int win; double mean, cspMicros; };
    std::vector<Passes> passes;
    for (int win : {2, 3, 5, 7, 11, 15})
    {
        std::vector<double> reps[3];
        std::vector<Point2f> out[3];
        Mat res;
        for (int r = 0; r < 9; r++)
            for (int m = 0; m < 3; m++)
            {
                if (m == 2 && r >= 3) continue;  // find4QuadCornerSubpix: ms per corner, 3 runs
                std::vector<Point2f> c = b.init;
                const auto t0 = std::chrono::steady_clock::now();
                if (m == 0) cornerSubPix(b.image, c, Size(win, win), Size(-1, -1), kCrit);
                else if (m == 1) cornerSubPixModelEx(b.image, c, Size(win, win), Size(-1, -1), kCrit, res);
                else find4QuadCornerSubpix(b.image, c, Size(win, win));
                reps[m].push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n);
                out[m] = c;
            }
        int fails = 0;
        double iters = 0;
        for (int i = 0; i < n; i++)
        {
            fails += res.at<double>(i, CORNER_COL_STATUS) >= CORNER_FAILED;
            iters += res.at<double>(i, CORNER_COL_ITERATIONS);
        }
        const double t[3] = {medianOf(reps[0]), medianOf(reps[1]), medianOf(reps[2])};
        char buf[256];
        snprintf(buf, sizeof(buf), "| %d | %d×%d | %.1f | %.1f | %.2f× | %.1f | %.4f | %.4f | %.4f | %d |\n", win, 2 * win + 1,
                 2 * win + 1, t[0], t[1], t[1] / t[0], t[2], rmsError(out[0], b.truth), rmsError(out[1], b.truth),
                 rmsError(out[2], b.truth, Point2f(-0.5f, -0.5f)), fails);
        o << buf;
        passes.push_back({win, iters / n, t[0]});
    }
    // the floor: one kernel pass per window, and the passes a fit takes (the iterations column:
    // one pass each, those of the coarse stage on every other row and column of windows from 17 x 17)
    o << "\nThe floor: one pass of the model kernel (" << subpix::modelKernel().name << ": values, Jacobian and normal "
         "equations of all pixels of the window; σ = 1.5 px, the corner at the centre) and the passes the default call "
         "takes per corner on the board above (mean of the iterations column; windows from 17×17 run their coarse stage "
         "on every other row and column, a quarter of the pixels).\n\n"
         "| winSize | pixels | exact pass µs | tanh pass µs | passes per corner | cv::cornerSubPix µs per corner |\n|---|---|---|---|---|---|\n";
    for (size_t k = 0; k < passes.size(); k++)
        o << format("| %d | %d | %.2f | %.2f | %.2f | %.1f |\n", passes[k].win, (2 * passes[k].win + 1) * (2 * passes[k].win + 1),
                    kernelPassMicros(passes[k].win, CORNER_MODEL_EXACT), kernelPassMicros(passes[k].win, CORNER_MODEL_TANH),
                    passes[k].mean, passes[k].cspMicros);
    // the detector with its own refinement, for scale
    std::vector<double> reps;
    std::vector<Point2f> sb;
    for (int r = 0; r < 3; r++)
    {
        const auto t0 = std::chrono::steady_clock::now();
        findChessboardCornersSB(b.image, Size(20, 15), sb, CALIB_CB_ACCURACY);
        reps.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n);
    }
    o << "\nfindChessboardCornersSB(CALIB_CB_ACCURACY) on the same image (detection and refinement): "
      << format("%.1f µs per corner", medianOf(reps)) << (sb.size() == b.truth.size() ? "" : " (board not found)") << ".\n";
    setNumThreads(prevThreads);
    return o.str();
}

std::string speed(int trials)
{
    std::ostringstream o;
    o << header("Speed relative to cv::cornerSubPix", "subpix_bench speed --trials " + std::to_string(trials));
    o << "Single thread (cv::setNumThreads(1), CornerModelParams::useThreads = false), window 31×31, the same " << trials
      << " corners (σ_f = 1.5, σ_n = 5, protocol above) for every method, eps 1e-4, 100 iterations; time per corner = median "
         "over 7 repetitions of the mean over all corners.\n\n";
    const int prevThreads = getNumThreads();
    setNumThreads(1);
    RNG rng(77);
    std::vector<Trial> set;
    for (int k = 0; k < trials; k++) set.push_back(makeTrial(rng, 1.5, 5, Mat()));
    double us[M_COUNT];
    for (int m = 0; m < M_COUNT; m++)
    {
        std::vector<double> reps;
        for (int r = 0; r < 7; r++)
        {
            const auto t0 = std::chrono::steady_clock::now();
            for (const Trial& tr : set) { Point2d p; refine((Method)m, tr, p); }
            reps.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / set.size());
        }
        us[m] = medianOf(reps);
    }
    setNumThreads(prevThreads);
    o << "| method | µs per corner | ratio to cv::cornerSubPix |\n|---|---|---|\n";
    for (int m = 0; m < M_COUNT; m++)
    {
        char buf[160];
        snprintf(buf, sizeof(buf), "| %s | %.1f | %.2f× |\n", kMethodName[m], us[m], us[m] / us[M_CORNERSUBPIX]);
        o << buf;
    }

    // multi-thread speed-up on full boards
    o << "\nFull boards (exact model, default parameters), " << getNumberOfCPUs() << " CPUs: wall time of one "
         "cornerSubPixModel call on all corners, 1 thread vs all threads (median of 5).\n\n"
         "| board (inner corners) | image | 1 thread ms | all threads ms | speed-up |\n|---|---|---|---|---|\n";
    const Size boards[] = {Size(9, 6), Size(20, 15)};
    for (Size inner : boards)
    {
        const BoardScene b = boardScene(inner, 40, 1.2, 3, rng);
        const std::vector<Point2f>& c0 = b.init;
        const Mat& img = b.image;
        const Size imgSize = img.size();
        double ms[2];
        for (int th = 0; th < 2; th++)
        {
            setNumThreads(th == 0 ? 1 : prevThreads);
            std::vector<double> reps;
            for (int r = 0; r < 5; r++)
            {
                std::vector<Point2f> c = c0;
                const auto t0 = std::chrono::steady_clock::now();
                cornerSubPixModel(img, c, Size(kWin, kWin), Size(-1, -1), kCrit);
                reps.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            }
            ms[th] = medianOf(reps);
        }
        setNumThreads(prevThreads);
        char buf[160];
        snprintf(buf, sizeof(buf), "| %d×%d | %d×%d | %.2f | %.2f | %.2f× |\n", inner.width, inner.height, imgSize.width,
                 imgSize.height, ms[0], ms[1], ms[0] / ms[1]);
        o << buf;
    }
    o << windowSpeed();
    return o.str();
}

// ---- PnP: the standard synthetic protocol
double rotErrDeg(const Mat& a, const Mat& b)
{
    Mat Ra, Rb, r; Rodrigues(a, Ra); Rodrigues(b, Rb);
    Rodrigues(Mat(Ra.t() * Rb), r);
    return norm(r) * 180 / CV_PI;
}

double pct(std::vector<double> v, double p)
{
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, (size_t)std::floor(p * (v.size() - 1) + 0.5))];
}

std::string pnp(int trials)
{
    std::ostringstream o;
    o << header("Weighted PnP on the standard synthetic protocol", "subpix_bench pnp --trials " + std::to_string(trials));
    o << "n = 50 points uniform in [−2, 2]×[−2, 2]×[4, 8] (camera frame), random rotation, f = 800 px, 640×480; "
         "per-point Gaussian noise σ_i ~ U(0, 5) px; a fraction of the points replaced by outliers uniform over the image; "
         << trials << " trials. Median and p90 of the rotation error (degrees) and of the relative translation error (%). "
         "solvePnPWeighted with: unit weights; scalar weights 1/σ_i; 2×2 covariances σ_i² I; boxplot weights "
         "(cornerWeights on |reprojection residual|, three rounds from the unit-weight pose). Outliers keep the σ_i "
         "drawn for them in the σ-based weightings.\n\n";
    o << "| outliers | method | rot. median ° | rot. p90 ° | transl. median % | transl. p90 % |\n|---|---|---|---|---|---|\n";
    const Matx33d K(800, 0, 320, 0, 800, 240, 0, 0, 1);
    const char* names[] = {"cv::solvePnP ITERATIVE", "cv::solvePnP SQPNP", "cv::solvePnPRansac (8 px)", "solvePnPWeighted, unit weights",
                           "solvePnPWeighted, 1/σ_i", "solvePnPWeighted, covariance σ_i² I", "solvePnPWeighted, boxplot"};
    const int M = 7;
    for (double outl : {0.0, 0.2, 0.4})
    {
        RNG rng(1234);
        std::vector<double> re[M], te[M];
        for (int k = 0; k < trials; k++)
        {
            Mat rvec(3, 1, CV_64F); rng.fill(rvec, RNG::UNIFORM, -CV_PI, CV_PI);
            Mat R; Rodrigues(rvec, R);
            std::vector<Point3d> pc, obj; std::vector<Point2d> img; std::vector<double> sig;
            const Mat tvec = (Mat_<double>(3, 1) << rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 6.0);
            for (int i = 0; i < 50; i++)
            {
                const Point3d c(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(4.0, 8.0));
                const Mat X = R.t() * (Mat(Vec3d(c.x, c.y, c.z - 6.0)) - (tvec - (Mat_<double>(3, 1) << 0, 0, 6.0)));
                obj.push_back(Point3d(X.at<double>(0), X.at<double>(1), X.at<double>(2)));
            }
            std::vector<Point2d> proj;
            projectPoints(obj, rvec, tvec, K, noArray(), proj);
            for (int i = 0; i < 50; i++)
            {
                const double s = rng.uniform(0.0, 5.0);
                sig.push_back(std::max(s, 0.05));
                Point2d p = proj[i] + Point2d(rng.gaussian(s), rng.gaussian(s));
                if (i < (int)std::lround(outl * 50)) p = Point2d(rng.uniform(0.0, 640.0), rng.uniform(0.0, 480.0));
                img.push_back(p);
            }
            Mat r[M], t[M];
            solvePnP(obj, img, K, noArray(), r[0], t[0], false, SOLVEPNP_ITERATIVE);
            solvePnP(obj, img, K, noArray(), r[1], t[1], false, SOLVEPNP_SQPNP);
            solvePnPRansac(obj, img, K, noArray(), r[2], t[2], false, 200, 8.0, 0.99, noArray(), SOLVEPNP_SQPNP);
            solvePnPWeighted(obj, img, K, noArray(), noArray(), r[3], t[3]);
            std::vector<double> winv; Mat cov(50, 4, CV_64F, Scalar(0));
            for (int i = 0; i < 50; i++) { winv.push_back(1 / sig[i]); cov.at<double>(i, 0) = cov.at<double>(i, 3) = sig[i] * sig[i]; }
            solvePnPWeighted(obj, img, K, noArray(), winv, r[4], t[4]);
            solvePnPWeighted(obj, img, K, noArray(), cov, r[5], t[5]);
            r[6] = r[3].clone(); t[6] = t[3].clone();
            for (int round = 0; round < 3; round++)
            {
                std::vector<Point2d> rp; projectPoints(obj, r[6], t[6], K, noArray(), rp);
                std::vector<double> res;
                for (int i = 0; i < 50; i++) res.push_back(norm(rp[i] - img[i]));
                Mat w; cornerWeights(res, w);
                Mat rr = r[6].clone(), tt = t[6].clone();
                if (solvePnPWeighted(obj, img, K, noArray(), w, rr, tt)) { r[6] = rr; t[6] = tt; }
            }
            for (int m = 0; m < M; m++)
            {
                if (r[m].empty()) { re[m].push_back(180); te[m].push_back(100); continue; }
                re[m].push_back(rotErrDeg(r[m], rvec));
                te[m].push_back(100 * norm(t[m] - tvec) / norm(tvec));
            }
        }
        for (int m = 0; m < M; m++)
        {
            char buf[200];
            snprintf(buf, sizeof(buf), "| %.0f %% | %s | %.3f | %.3f | %.3f | %.3f |\n", outl * 100, names[m],
                     pct(re[m], 0.5), pct(re[m], 0.9), pct(te[m], 0.5), pct(te[m], 0.9));
            o << buf;
        }
        std::cerr << "." << std::flush;
    }
    std::cerr << "\n";
    return o.str();
}

// ---- end to end: rendered boards with stray light (paper Sec. 4.2-4.3 situation)
std::string pose(int trials)
{
    std::ostringstream o;
    o << header("Pose from rendered boards with stray light: cornerSubPix → solvePnP vs cornerSubPixModel → cornerWeights → solvePnPWeighted",
                "subpix_bench pose --trials " + std::to_string(trials));
    o << "Half the paper's camera (f = 3500 px, 1296×972), boards of 20 mm squares, yaw/pitch/roll ∈ [−π/4, π/4], "
         "t = (U(−20, 20), U(−15, 15), U(950, 1050)) mm, rendered exactly (4×4 supersampling, PSF σ = 1 px), noise σ_n = 2, "
         "8-bit. Polluted: a bright Gaussian blob (amplitude U(100, 200) gray levels, σ = 1.5 squares) centred on a random "
         "inner corner is added before quantisation, like the paper's infrared source. Initial corners = truth + U(−1, 1) px; "
         "window: half the corner spacing minus 1, at most 15. A = cv::cornerSubPix → cv::solvePnP (ITERATIVE); "
         "B = cornerSubPixModelEx → cornerWeights (boxplot) → solvePnPWeighted. " << trials << " trials per row. "
         "Rejected: share of the corners within 1.5 blob σ of its centre (polluted) or beyond 3 σ (clean) that got weight 0.\n\n";
    o << "| board | images | A rot. median ° | B rot. median ° | A transl. median mm | B transl. median mm | B/A rot. | polluted corners rejected | clean corners rejected |\n"
         "|---|---|---|---|---|---|---|---|---|\n";
    const double f = 3500;
    const Mat K = (Mat_<double>(3, 3) << f, 0, 648, 0, f, 486, 0, 0, 1);
    const Size imgSize(1296, 972);
    for (Size inner : {Size(9, 6), Size(6, 6)})
        for (int polluted = 0; polluted < 2; polluted++)
        {
            RNG rng(555 + inner.width * 10 + polluted);
            const Size squares(inner.width + 1, inner.height + 1);
            std::vector<double> ra, rb, ta, tb;
            double rejP = 0, nP = 0, rejC = 0, nC = 0;
            for (int k = 0; k < trials; k++)
            {
                const Matx33d R = eulerToR(rng.uniform(-CV_PI / 4, CV_PI / 4), rng.uniform(-CV_PI / 4, CV_PI / 4), rng.uniform(-CV_PI / 4, CV_PI / 4));
                const Vec3d centre(squares.width * kSquare / 2, squares.height * kSquare / 2, 0);
                const Vec3d tc(rng.uniform(-20.0, 20.0), rng.uniform(-15.0, 15.0), rng.uniform(950.0, 1050.0));
                const Vec3d t = tc - R * centre;
                Mat rvec; Rodrigues(Mat(R), rvec);
                const Mat tvec = (Mat_<double>(3, 1) << t[0], t[1], t[2]);
                Mat truth;
                projectChessboardCorners(truth, K, noArray(), rvec, tvec, squares, kSquare);
                // render the board's bounding box (plus a margin)
                std::vector<Point3d> outer = {Point3d(0, 0, 0), Point3d(squares.width * kSquare, 0, 0),
                                              Point3d(0, squares.height * kSquare, 0), Point3d(squares.width * kSquare, squares.height * kSquare, 0)};
                std::vector<Point2d> oc; projectPoints(outer, rvec, tvec, K, noArray(), oc);
                Rect box = boundingRect(std::vector<Point2f>(oc.begin(), oc.end()));
                box.x -= 30; box.y -= 30; box.width += 60; box.height += 60;
                box &= Rect(Point(0, 0), imgSize);
                Mat fimg;
                renderChessboard(fimg, box, K, noArray(), rvec, tvec, squares, kSquare, 30, 200, 1.0, 4);
                const int nc = (int)truth.total();
                const int ib = rng.uniform(0, nc);
                const Point2d blob(truth.at<Vec2d>(ib)[0] - box.x, truth.at<Vec2d>(ib)[1] - box.y);
                double spacing = 1e9;
                for (int j = 0; j < inner.height; j++)
                    for (int i = 0; i + 1 < inner.width; i++)
                    {
                        const Vec2d a = truth.at<Vec2d>(j * inner.width + i), b = truth.at<Vec2d>(j * inner.width + i + 1);
                        spacing = std::min(spacing, norm(a - b));
                    }
                for (int j = 0; j + 1 < inner.height; j++)
                    for (int i = 0; i < inner.width; i++)
                        spacing = std::min(spacing, norm(truth.at<Vec2d>(j * inner.width + i) - truth.at<Vec2d>((j + 1) * inner.width + i)));
                const double blobSigma = 1.5 * spacing;
                if (polluted)
                {
                    const double amp = rng.uniform(100.0, 200.0);
                    for (int y = 0; y < fimg.rows; y++)
                        for (int x = 0; x < fimg.cols; x++)
                        {
                            const double d2 = (x - blob.x) * (x - blob.x) + (y - blob.y) * (y - blob.y);
                            fimg.at<float>(y, x) += (float)(amp * std::exp(-0.5 * d2 / (blobSigma * blobSigma)));
                        }
                }
                Mat nz(fimg.size(), CV_32F); rng.fill(nz, RNG::NORMAL, 0, 2); fimg += nz;
                Mat img; fimg.convertTo(img, CV_8U);
                std::vector<Point2f> init;
                std::vector<Point3f> obj;
                for (int i = 0; i < nc; i++)
                {
                    init.push_back(Point2f((float)(truth.at<Vec2d>(i)[0] - box.x + rng.uniform(-1.0, 1.0)),
                                           (float)(truth.at<Vec2d>(i)[1] - box.y + rng.uniform(-1.0, 1.0))));
                    obj.push_back(Point3f((float)((i % inner.width + 1) * kSquare), (float)((i / inner.width + 1) * kSquare), 0.f));
                }
                const int win = std::max(2, std::min(15, (int)std::floor(spacing / 2) - 1));
                const Mat Kroi = (Mat_<double>(3, 3) << f, 0, 648 - box.x, 0, f, 486 - box.y, 0, 0, 1);
                std::vector<Point2f> ca = init, cb = init;
                cornerSubPix(img, ca, Size(win, win), Size(-1, -1), kCrit);
                Mat r1, t1; solvePnP(obj, ca, Kroi, noArray(), r1, t1, false, SOLVEPNP_ITERATIVE);
                Mat res, w; cornerSubPixModelEx(img, cb, Size(win, win), Size(-1, -1), kCrit, res);
                cornerWeights(res, w);
                Mat r2, t2;
                if (!solvePnPWeighted(obj, cb, Kroi, noArray(), w, r2, t2)) { r2 = Mat::zeros(3, 1, CV_64F); t2 = Mat::zeros(3, 1, CV_64F); }
                ra.push_back(rotErrDeg(r1, rvec)); rb.push_back(rotErrDeg(r2, rvec));
                ta.push_back(norm(t1 - tvec)); tb.push_back(norm(t2 - tvec));
                for (int i = 0; i < nc; i++)
                {
                    const double d = std::hypot(truth.at<Vec2d>(i)[0] - box.x - blob.x, truth.at<Vec2d>(i)[1] - box.y - blob.y);
                    const bool rej = w.at<double>(i) == 0;
                    if (polluted && d < 1.5 * blobSigma) { nP++; rejP += rej; }
                    else if (!polluted || d > 3 * blobSigma) { nC++; rejC += rej; }
                }
            }
            char buf[256];
            const double a = pct(ra, 0.5), b = pct(rb, 0.5);
            snprintf(buf, sizeof(buf), "| %d×%d | %s | %.5f | %.5f | %.4f | %.4f | %.2f | %s | %.1f %% |\n", inner.width, inner.height,
                     polluted ? "polluted" : "clean", a, b, pct(ta, 0.5), pct(tb, 0.5), b / a,
                     polluted ? cv::format("%.1f %%", 100 * rejP / std::max(1.0, nP)).c_str() : "–", 100 * rejC / std::max(1.0, nC));
            o << buf;
            std::cerr << "." << std::flush;
        }
    std::cerr << "\n";
    return o.str();
}

// ---- figures from the committed tables (doc/results/*.md)
struct Series { std::string name; Scalar color; std::vector<double> y; };

//! rows of a markdown table whose first cell is a number, split into cells
std::vector<std::vector<double> > readTable(const std::string& path)
{
    std::ifstream f(path);
    std::vector<std::vector<double> > rows;
    std::string line;
    while (std::getline(f, line))
    {
        if (line.size() < 4 || line[0] != '|' || !(std::isdigit((unsigned char)line[2]) || (line[2] == '-' && std::isdigit((unsigned char)line[3])))) continue;
        std::vector<double> r;
        std::stringstream ss(line.substr(1));
        std::string cell;
        while (std::getline(ss, cell, '|')) r.push_back(std::atof(cell.c_str()));
        rows.push_back(r);
    }
    return rows;
}

Mat plotPanel(const std::string& title, const std::string& xlabel, const std::vector<double>& x, const std::vector<Series>& ser,
              bool logY, double y0, double y1, double hline = -1)
{
    const int W = 400, H = 320, L = 60, R = 10, T = 30, B = 40;
    Mat img(H, W, CV_8UC3, Scalar(255, 255, 255));
    const double x0 = x.front(), x1 = x.back();
    auto X = [&](double v) { return cvRound(L + (v - x0) / (x1 - x0) * (W - L - R)); };
    auto Y = [&](double v) {
        const double t = logY ? (std::log10(std::max(v, 1e-9)) - std::log10(y0)) / (std::log10(y1) - std::log10(y0)) : (v - y0) / (y1 - y0);
        return cvRound(H - B - t * (H - T - B));
    };
    rectangle(img, Point(L, T), Point(W - R, H - B), Scalar(0, 0, 0));
    const std::vector<double> ticks = logY ? std::vector<double>{0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5}
                                           : std::vector<double>{0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06};
    for (double t : ticks)
    {
        if (t < y0 || t > y1) continue;
        line(img, Point(L, Y(t)), Point(W - R, Y(t)), Scalar(225, 225, 225));
        putText(img, format("%g", t), Point(4, Y(t) + 4), FONT_HERSHEY_SIMPLEX, 0.35, Scalar(0, 0, 0), 1, LINE_AA);
    }
    for (double v : x) putText(img, format("%g", v), Point(X(v) - 8, H - B + 14), FONT_HERSHEY_SIMPLEX, 0.35, Scalar(0, 0, 0), 1, LINE_AA);
    if (hline > 0) line(img, Point(L, Y(hline)), Point(W - R, Y(hline)), Scalar(0, 140, 255), 1, LINE_AA);
    for (size_t k = 0; k < ser.size(); k++)
    {
        for (size_t i = 0; i + 1 < x.size(); i++)
            line(img, Point(X(x[i]), Y(ser[k].y[i])), Point(X(x[i + 1]), Y(ser[k].y[i + 1])), ser[k].color, 2, LINE_AA);
        for (size_t i = 0; i < x.size(); i++) circle(img, Point(X(x[i]), Y(ser[k].y[i])), 3, ser[k].color, FILLED, LINE_AA);
        putText(img, ser[k].name, Point(L + 8, T + 16 + 14 * (int)k), FONT_HERSHEY_SIMPLEX, 0.4, ser[k].color, 1, LINE_AA);
    }
    putText(img, title, Point(L, T - 10), FONT_HERSHEY_SIMPLEX, 0.45, Scalar(0, 0, 0), 1, LINE_AA);
    putText(img, xlabel, Point(W / 2 - 20, H - 8), FONT_HERSHEY_SIMPLEX, 0.4, Scalar(0, 0, 0), 1, LINE_AA);
    return img;
}

//! accuracy.png (RMS error vs sigma_f for each sigma_n, with the CRLB; the paper's Fig. 6) and
//! distortion.png (RMS error vs k1; Fig. 9) from the tables in dir
int plots(const std::string& dir)
{
    const std::vector<std::vector<double> > acc = readTable(dir + "/accuracy.md"), dis = readTable(dir + "/distortion.md");
    if (acc.empty() || dis.empty()) { std::cerr << "error: no accuracy.md / distortion.md tables in " << dir << "\n"; return 1; }
    const Scalar red(40, 40, 220), blue(200, 90, 0), green(60, 160, 60), black(0, 0, 0), violet(160, 60, 160);
    std::vector<Mat> panels;
    for (double sn : {2.0, 5.0, 10.0, 20.0})
    {
        std::vector<double> x;
        std::vector<Series> ser = {{"cv::cornerSubPix", red, {}}, {"EXACT", blue, {}}, {"TANH", green, {}}, {"CRLB", black, {}}};
        for (const std::vector<double>& r : acc)
            if (r.size() >= 16 && r[1] == sn)
            {
                x.push_back(r[0]);
                ser[0].y.push_back(r[3]); ser[1].y.push_back(r[7]); ser[2].y.push_back(r[11]); ser[3].y.push_back(r[2]);
            }
        if (x.size() < 2) continue;
        panels.push_back(plotPanel(format("RMS radial error (px), sigma_n = %g", sn), "sigma_f (px)", x, ser, true, 0.002, 0.5));
    }
    Mat a; hconcat(panels, a);
    imwrite(dir + "/accuracy.png", a);
    std::vector<double> x;
    std::vector<Series> ser = {{"cv::cornerSubPix", red, {}}, {"EXACT", blue, {}}, {"EXACT + curvedEdges", violet, {}},
                               {"CRLB, straight edges", black, {}}, {"CRLB, curved edges (9 parameters)", Scalar(128, 128, 128), {}},
                               {"EXACT + lens", green, {}}};
    // columns: k1, CRLB 7, CRLB 9, then RMS and failures per method (the lens fit last), the ratios
    for (const std::vector<double>& r : dis)
        if (r.size() >= 15)
        {
            x.push_back(r[0]);
            ser[0].y.push_back(r[3]); ser[1].y.push_back(r[5]); ser[2].y.push_back(r[9]); ser[3].y.push_back(r[1]); ser[4].y.push_back(r[2]);
            ser[5].y.push_back(r[11]);
        }
    imwrite(dir + "/distortion.png", plotPanel("RMS radial error (px), orange: 0.010 target", "k1", x, ser, false, 0, 0.06, 0.010));
    std::cerr << "wrote " << dir << "/accuracy.png, " << dir << "/distortion.png\n";
    return 0;
}

void emit(const std::string& text, const std::string& path)
{
    std::cout << text << std::endl;
    if (!path.empty())
    {
        std::ofstream f(path);
        f << text;
        std::cerr << "wrote " << path << "\n";
    }
}

} // namespace

int main(int argc, char** argv)
{
    std::string what = argc > 1 ? argv[1] : "";
    int trials = -1;
    std::string out, outdir, data;
    for (int i = 2; i < argc; i++)
    {
        const std::string a = argv[i];
        if (a == "--trials" && i + 1 < argc) trials = std::atoi(argv[++i]);
        else if (a == "--out" && i + 1 < argc) out = argv[++i];
        else if (a == "--outdir" && i + 1 < argc) outdir = argv[++i];
        else if (a == "--data" && i + 1 < argc) data = argv[++i];
        else { std::cerr << "unknown argument " << a << "\n"; return 2; }
    }
    try
    {
        if (what == "accuracy") emit(accuracy(trials > 0 ? trials : 100), out);
        else if (what == "distortion") emit(distortion(trials > 0 ? trials : 100), out);
        else if (what == "fisheye") emit(fisheyeSweep(trials > 0 ? trials : 100), out);
        else if (what == "speed") emit(speed(trials > 0 ? trials : 200), out);
        else if (what == "windows") emit(windowSpeed(), out);
        else if (what == "pnp") emit(pnp(trials > 0 ? trials : 500), out);
        else if (what == "pose") emit(pose(trials > 0 ? trials : 50), out);
        else if (what == "plot") return plots(outdir.empty() ? std::string("doc/results") : outdir);
        else if (what == "lcorner") emit(lcorners(trials > 0 ? trials : 100), out);
        else if (what == "markers") emit(markerStudy(trials > 0 ? trials : 30), out);
        else if (what == "robustness") emit(robustness(trials > 0 ? trials : 100), out);
        else if (what == "features") emit(features(data.empty() ? std::string("samples/data") : data), out);
        else if (what == "all")
        {
            const std::string d = outdir.empty() ? std::string() : outdir + "/";
            emit(accuracy(trials > 0 ? trials : 100), d.empty() ? "" : d + "accuracy.md");
            emit(distortion(trials > 0 ? trials : 100), d.empty() ? "" : d + "distortion.md");
            emit(fisheyeSweep(trials > 0 ? trials : 100), d.empty() ? "" : d + "fisheye.md");
            emit(speed(trials > 0 ? 2 * trials : 200), d.empty() ? "" : d + "speed.md");
            emit(pnp(trials > 0 ? 5 * trials : 500), d.empty() ? "" : d + "pnp.md");
            emit(pose(trials > 0 ? trials / 2 : 50), d.empty() ? "" : d + "pose.md");
        }
        else
        {
            std::cerr << "usage: subpix_bench accuracy|distortion|fisheye|speed|windows|pnp|pose|lcorner|features|markers|robustness|plot|all [--trials N] [--out FILE] [--outdir DIR] [--data DIR]\n";
            return 2;
        }
    }
    catch (const cv::Exception& e)
    {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
