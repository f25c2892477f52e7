// Benchmark study of cornerSubPixModel: accuracy against the Cramér–Rao lower bound on the
// synthetic protocol of Yang et al. 2018, Sec. 4.1, the radial-distortion sweep (their Fig. 9),
// and speed as a ratio to cv::cornerSubPix measured in the same run on the same corners.
//
//   subpix_bench accuracy   [--trials N] [--out FILE.md]
//   subpix_bench distortion [--trials N] [--out FILE.md]
//   subpix_bench speed      [--trials N] [--out FILE.md]
//   subpix_bench all        [--trials N] [--outdir DIR]
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/subpix.hpp>

#include <Eigen/Dense>
#include "corner_fit.hpp"  // the model (value + Jacobian) for the Fisher information

#include <algorithm>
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
};

Matx33d eulerToR(double yaw, double pitch, double roll)
{
    const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
    const double cr = std::cos(roll), sr = std::sin(roll);
    const Matx33d Rz(cy, -sy, 0, sy, cy, 0, 0, 0, 1), Ry(cp, 0, sp, 0, 1, 0, -sp, 0, cp), Rx(1, 0, 0, 0, cr, -sr, 0, sr, cr);
    return Rz * Ry * Rx;
}

//! One trial: random pose and gray levels from Table 1, one random inner corner rendered exactly
//! (supersampled, PSF, pixel-integrated), noise, 8-bit quantisation, initial corner = truth + U(-1,1).
Trial makeTrial(RNG& rng, double psf, double noise, const Mat& dist, const Vec3d* fixedT = 0)
{
    for (;;)
    {
        const double yaw = rng.uniform(-CV_PI / 4, CV_PI / 4), pitch = rng.uniform(-CV_PI / 4, CV_PI / 4);
        const double roll = rng.uniform(-CV_PI / 4, CV_PI / 4);
        Vec3d tc = fixedT ? *fixedT : Vec3d(rng.uniform(-40.0, 40.0), rng.uniform(-30.0, 30.0), rng.uniform(950.0, 1050.0));
        const Matx33d R = eulerToR(yaw, pitch, roll);
        // t places the board centre; the renderer's board frame starts at the board's corner
        const Vec3d centre(kBoardSquares.width * kSquare / 2, kBoardSquares.height * kSquare / 2, 0);
        const Vec3d t = tc - R * centre;
        Mat rvec; Rodrigues(Mat(R), rvec);
        const Mat tvec = (Mat_<double>(3, 1) << t[0], t[1], t[2]);
        Mat corners;
        projectChessboardCorners(corners, cameraMatrix(), dist, rvec, tvec, kBoardSquares, kSquare);
        const int ni = kBoardSquares.width - 1, nj = kBoardSquares.height - 1;
        const int i = rng.uniform(1, ni + 1), j = rng.uniform(1, nj + 1);
        const Vec2d c = corners.at<Vec2d>((j - 1) * ni + (i - 1));
        // true edge directions: images of the board axes through the corner
        std::vector<Point3d> obj = {Point3d(i * kSquare, j * kSquare, 0), Point3d(i * kSquare + 0.01, j * kSquare, 0),
                                    Point3d(i * kSquare, j * kSquare + 0.01, 0)};
        std::vector<Point2d> img;
        projectPoints(obj, rvec, tvec, cameraMatrix(), dist, img);
        Trial tr;
        tr.alpha = std::atan2(img[1].y - img[0].y, img[1].x - img[0].x);
        tr.beta = std::atan2(img[2].y - img[0].y, img[2].x - img[0].x);
        double shear = std::abs(std::remainder(tr.beta - tr.alpha, CV_PI));
        if (shear < CV_PI / 6) continue;  // keep the protocol within the module's documented 30..150 degrees
        tr.gMax = rng.uniform(191.0, 255.0); tr.gMin = rng.uniform(0.0, 63.0);
        const int half = 24;
        tr.origin = Point(cvRound(c[0]) - half, cvRound(c[1]) - half);
        if (tr.origin.x < 0 || tr.origin.y < 0 || tr.origin.x + 2 * half + 1 > 2592 || tr.origin.y + 2 * half + 1 > 1944) continue;
        Mat f;
        renderChessboard(f, Rect(tr.origin, Size(2 * half + 1, 2 * half + 1)), cameraMatrix(), dist, rvec, tvec,
                         kBoardSquares, kSquare, tr.gMin, tr.gMax, psf, 8);
        Mat n(f.size(), CV_32F);
        rng.fill(n, RNG::NORMAL, 0, noise);
        f += n;
        f.convertTo(tr.image, CV_8U);
        tr.truth = Point2d(c[0] - tr.origin.x, c[1] - tr.origin.y);
        tr.init = tr.truth + Point2d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
        return tr;
    }
}

//! Cramér–Rao bound of the radial position error (sqrt of trace of the 2x2 block of F^-1), exact
//! model with pixel integration, all 7 parameters unknown, noise variance noise^2 + 1/12.
double crlb(const Trial& tr, double psf, double noise)
{
    const Point c(cvRound(tr.init.x), cvRound(tr.init.y));
    subpix::CornerFrame f;
    double p[subpix::NPARAMS] = {tr.truth.x - c.x, tr.truth.y - c.y, tr.alpha, tr.beta, std::max(psf, 0.05),
                                 0.5 * (tr.gMax - tr.gMin), 0.5 * (tr.gMax + tr.gMin)};
    if (!f.set(CORNER_MODEL_EXACT, p, 1.203)) return 0;
    subpix::PixelQuadrature q; q.set(4);
    Eigen::Matrix<double, 7, 7> F = Eigen::Matrix<double, 7, 7>::Zero();
    Eigen::Matrix<double, 7, 1> J;
    for (int v = -kWin; v <= kWin; v++)
        for (int u = -kWin; u <= kWin; u++)
        {
            subpix::modelAt(f, q, u, v, J.data());
            F += J * J.transpose();
        }
    F /= noise * noise + 1.0 / 12;
    const Eigen::Matrix<double, 7, 7> Fi = F.inverse();
    return std::sqrt(Fi(0, 0) + Fi(1, 1));
}

enum Method { M_CORNERSUBPIX = 0, M_EXACT, M_TANH, M_COUNT };
const char* kMethodName[M_COUNT] = {"cv::cornerSubPix", "cornerSubPixModel EXACT", "cornerSubPixModel TANH"};

const TermCriteria kCrit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);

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
        prm.model = m == M_EXACT ? CORNER_MODEL_EXACT : CORNER_MODEL_TANH;
        prm.useThreads = threads;
        Mat res;
        cornerSubPixModelEx(tr.image, c, Size(kWin, kWin), Size(-1, -1), kCrit, res, prm);
        ok = res.at<double>(0, CORNER_COL_STATUS) < CORNER_FAILED;
        if (!ok && std::getenv("SUBPIX_BENCH_VERBOSE")) std::cerr << "status " << res.row(0) << "\n";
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

//! runs all methods on the same trials; errors > 0.5 px or reported failures count as failures
//! (and are left out of RMS/p95, so that a few failures do not hide the accuracy of the rest)
void runCell(RNG& rng, int trials, double psf, double noise, const Mat& dist, const Vec3d* t, Stats st[M_COUNT], double& crlbRms)
{
    double c2 = 0;
    for (int k = 0; k < trials; k++)
    {
        const Trial tr = makeTrial(rng, psf, noise, dist, t);
        const double b = crlb(tr, psf, noise);
        c2 += b * b;
        for (int m = 0; m < M_COUNT; m++)
        {
            Point2d r;
            const bool ok = refine((Method)m, tr, r);
            const double e = std::hypot(r.x - tr.truth.x, r.y - tr.truth.y);
            if (!ok || e > 0.5) { st[m].failures++; if (std::getenv("SUBPIX_BENCH_VERBOSE")) std::cerr << "fail " << kMethodName[m] << " ok=" << ok << " err=" << e << "\n"; }
            else st[m].err.push_back(e);
        }
    }
    crlbRms = std::sqrt(c2 / trials);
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
         "from Table 1 (shear limited to 30°..150°), rendered exactly (8×8 supersampling, Gaussian PSF σ_f, pixel "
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

std::string distortion(int trials)
{
    std::ostringstream o;
    o << header("Radial distortion sweep (paper Fig. 9)", "subpix_bench distortion --trials " + std::to_string(trials));
    o << "σ_f = 1.5, σ_n = 2 gray levels, board centre at t = (115, 80, 1000) mm, other settings as above; k1 from −5 to 5 "
         "(first-order radial distortion on normalised coordinates). RMS radial error in px over " << trials << " trials.\n\n";
    o << "| k1 | CRLB (no distortion) | ";
    for (int m = 0; m < M_COUNT; m++) o << kMethodName[m] << " RMS | fail | ";
    o << "\n|---|---|";
    for (int m = 0; m < M_COUNT; m++) o << "---|---|";
    o << "\n";
    RNG rng(9);
    const Vec3d t(115, 80, 1000);
    for (int k1 = -5; k1 <= 5; k1++)
    {
        const Mat dist = (Mat_<double>(1, 5) << k1, 0, 0, 0, 0);
        Stats st[M_COUNT]; double cr;
        runCell(rng, trials, 1.5, 2, dist, &t, st, cr);
        char buf[128];
        snprintf(buf, sizeof(buf), "| %d | %.4f | ", k1, cr);
        o << buf;
        for (int m = 0; m < M_COUNT; m++)
        {
            snprintf(buf, sizeof(buf), "%.4f | %d | ", st[m].rms(), st[m].failures);
            o << buf;
        }
        o << "\n";
        std::cerr << "." << std::flush;
    }
    std::cerr << "\n";
    return o.str();
}

double medianOf(std::vector<double> v) { std::sort(v.begin(), v.end()); return v[v.size() / 2]; }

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
        const Size squares(inner.width + 1, inner.height + 1);
        const double sq = 40;  // px per square at unit depth
        const Size imgSize((squares.width + 2) * (int)sq, (squares.height + 2) * (int)sq);
        const Mat K = (Mat_<double>(3, 3) << sq, 0, sq, 0, sq, sq, 0, 0, 1);
        const Mat rvec = (Mat_<double>(3, 1) << 0.05, -0.08, 0.1), tvec = (Mat_<double>(3, 1) << 0.3, 0.2, 1.05);
        Mat f, img;
        renderChessboard(f, Rect(Point(0, 0), imgSize), K, noArray(), rvec, tvec, squares, 1.0, 30, 220, 1.2, 4);
        Mat n(f.size(), CV_32F); rng.fill(n, RNG::NORMAL, 0, 3); f += n; f.convertTo(img, CV_8U);
        Mat truth; projectChessboardCorners(truth, K, noArray(), rvec, tvec, squares, 1.0);
        std::vector<Point2f> c0;
        for (int i = 0; i < (int)truth.total(); i++)
            c0.push_back(Point2f((float)truth.at<Vec2d>(i)[0] + rng.uniform(-1.f, 1.f), (float)truth.at<Vec2d>(i)[1] + rng.uniform(-1.f, 1.f)));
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
    return o.str();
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
    std::string out, outdir;
    for (int i = 2; i < argc; i++)
    {
        const std::string a = argv[i];
        if (a == "--trials" && i + 1 < argc) trials = std::atoi(argv[++i]);
        else if (a == "--out" && i + 1 < argc) out = argv[++i];
        else if (a == "--outdir" && i + 1 < argc) outdir = argv[++i];
        else { std::cerr << "unknown argument " << a << "\n"; return 2; }
    }
    try
    {
        if (what == "accuracy") emit(accuracy(trials > 0 ? trials : 100), out);
        else if (what == "distortion") emit(distortion(trials > 0 ? trials : 100), out);
        else if (what == "speed") emit(speed(trials > 0 ? trials : 200), out);
        else if (what == "all")
        {
            const std::string d = outdir.empty() ? std::string() : outdir + "/";
            emit(accuracy(trials > 0 ? trials : 100), d.empty() ? "" : d + "accuracy.md");
            emit(distortion(trials > 0 ? trials : 100), d.empty() ? "" : d + "distortion.md");
            emit(speed(trials > 0 ? 2 * trials : 200), d.empty() ? "" : d + "speed.md");
        }
        else
        {
            std::cerr << "usage: subpix_bench accuracy|distortion|speed|all [--trials N] [--out FILE] [--outdir DIR]\n";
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
