// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The weighted PnP on the standard synthetic protocol, and pose end to end on rendered boards.
#include "bench_common.hpp"
#include "samples_utility.hpp"  // the window from the corner spacing, as the samples choose it
#include "test_pose_views.hpp"  // the module test's synthetic views of known image noise

namespace bench {

// ---- PnP: the standard synthetic protocol
static double sqr(double x) { return x * x; }

//! the angle of Ra^T Rb: atan2 of its sine and cosine parts (cv::Rodrigues of a matrix returns 0
//! below 1e-5 rad, 0.0006 degrees, which the weighted pose's errors reach)
double rotErrDeg(const Mat& a, const Mat& b)
{
    Mat Ra, Rb; Rodrigues(a, Ra); Rodrigues(b, Rb);
    const Matx33d D(Mat(Ra.t() * Rb));
    const double s = 0.5 * std::sqrt(sqr(D(2, 1) - D(1, 2)) + sqr(D(0, 2) - D(2, 0)) + sqr(D(1, 0) - D(0, 1)));
    return std::atan2(s, 0.5 * (D(0, 0) + D(1, 1) + D(2, 2) - 1)) * 180 / CV_PI;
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

//! one rendered view of the pose protocol: a board of inner x inner corners at a random pose, with
//! (polluted) a bright blob on a random inner corner, 8-bit; its initial corners, truth and window
struct PoseView
{
    static const Size kImage;
    static const double kF;
    Mat img, rvec, tvec, Kroi, truth;  // truth: the corners in the image's frame (CV_64FC2)
    Rect box;                          // the rendered part of the 1296 x 972 image
    std::vector<Point2f> init;
    std::vector<Point3f> obj;
    Point2d blob;
    double blobSigma = 0;
    int win = 0;

    //! supersample: the render's samples per pixel along each axis (at 4 the samples' staircase
    //! moves the corners by about their own noise at sigma_n = 2: the posecov study renders at 8)
    PoseView(Size inner, bool polluted, RNG& rng, int supersample = 4)
    {
        const Mat K = (Mat_<double>(3, 3) << kF, 0, 648, 0, kF, 486, 0, 0, 1);
        const Size squares(inner.width + 1, inner.height + 1);
        const Matx33d R = eulerToR(rng.uniform(-CV_PI / 4, CV_PI / 4), rng.uniform(-CV_PI / 4, CV_PI / 4), rng.uniform(-CV_PI / 4, CV_PI / 4));
        const Vec3d centre(squares.width * kSquare / 2, squares.height * kSquare / 2, 0);
        const Vec3d tc(rng.uniform(-20.0, 20.0), rng.uniform(-15.0, 15.0), rng.uniform(950.0, 1050.0));
        const Vec3d t = tc - R * centre;
        Rodrigues(Mat(R), rvec);
        tvec = (Mat_<double>(3, 1) << t[0], t[1], t[2]);
        projectChessboardCorners(truth, K, noArray(), rvec, tvec, squares, kSquare);
        // render the board's bounding box (plus a margin)
        std::vector<Point3d> outer = {Point3d(0, 0, 0), Point3d(squares.width * kSquare, 0, 0),
                                      Point3d(0, squares.height * kSquare, 0), Point3d(squares.width * kSquare, squares.height * kSquare, 0)};
        std::vector<Point2d> oc; projectPoints(outer, rvec, tvec, K, noArray(), oc);
        box = boundingRect(std::vector<Point2f>(oc.begin(), oc.end()));
        box.x -= 30; box.y -= 30; box.width += 60; box.height += 60;
        box &= Rect(Point(0, 0), kImage);
        Mat fimg;
        renderChessboard(fimg, box, K, noArray(), rvec, tvec, squares, kSquare, 30, 200, 1.0, supersample);
        const int nc = (int)truth.total();
        const int ib = rng.uniform(0, nc);
        blob = Point2d(truth.at<Vec2d>(ib)[0] - box.x, truth.at<Vec2d>(ib)[1] - box.y);
        double spacing = 1e9;
        for (int j = 0; j < inner.height; j++)
            for (int i = 0; i + 1 < inner.width; i++)
                spacing = std::min(spacing, norm(truth.at<Vec2d>(j * inner.width + i) - truth.at<Vec2d>(j * inner.width + i + 1)));
        for (int j = 0; j + 1 < inner.height; j++)
            for (int i = 0; i < inner.width; i++)
                spacing = std::min(spacing, norm(truth.at<Vec2d>(j * inner.width + i) - truth.at<Vec2d>((j + 1) * inner.width + i)));
        blobSigma = 1.5 * spacing;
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
        fimg.convertTo(img, CV_8U);
        for (int i = 0; i < nc; i++)
        {
            init.push_back(Point2f((float)(truth.at<Vec2d>(i)[0] - box.x + rng.uniform(-1.0, 1.0)),
                                   (float)(truth.at<Vec2d>(i)[1] - box.y + rng.uniform(-1.0, 1.0))));
            obj.push_back(Point3f((float)((i % inner.width + 1) * kSquare), (float)((i / inner.width + 1) * kSquare), 0.f));
        }
        win = subpix_samples::windowForSpacing(spacing);
        Kroi = (Mat_<double>(3, 3) << kF, 0, 648 - box.x, 0, kF, 486 - box.y, 0, 0, 1);
    }
    //! distance of corner i from the blob's centre (px)
    double fromBlob(int i) const
    {
        return std::hypot(truth.at<Vec2d>(i)[0] - box.x - blob.x, truth.at<Vec2d>(i)[1] - box.y - blob.y);
    }
};
const Size PoseView::kImage(1296, 972);
const double PoseView::kF = 3500;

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
    for (Size inner : {Size(9, 6), Size(6, 6)})
        for (int polluted = 0; polluted < 2; polluted++)
        {
            RNG rng(555 + inner.width * 10 + polluted);
            std::vector<double> ra, rb, ta, tb;
            double rejP = 0, nP = 0, rejC = 0, nC = 0;
            for (int k = 0; k < trials; k++)
            {
                const PoseView v(inner, polluted != 0, rng);
                std::vector<Point2f> ca = v.init, cb = v.init;
                cornerSubPix(v.img, ca, Size(v.win, v.win), Size(-1, -1), kCrit);
                Mat r1, t1; solvePnP(v.obj, ca, v.Kroi, noArray(), r1, t1, false, SOLVEPNP_ITERATIVE);
                Mat res, w; cornerSubPixModelEx(v.img, cb, Size(v.win, v.win), Size(-1, -1), kCrit, res);
                cornerWeights(res, w);
                Mat r2, t2;
                if (!solvePnPWeighted(v.obj, cb, v.Kroi, noArray(), w, r2, t2)) { r2 = Mat::zeros(3, 1, CV_64F); t2 = Mat::zeros(3, 1, CV_64F); }
                ra.push_back(rotErrDeg(r1, v.rvec)); rb.push_back(rotErrDeg(r2, v.rvec));
                ta.push_back(norm(t1 - v.tvec)); tb.push_back(norm(t2 - v.tvec));
                for (int i = 0; i < (int)v.init.size(); i++)
                {
                    const double d = v.fromBlob(i);
                    const bool rej = w.at<double>(i) == 0;
                    if (polluted && d < 1.5 * v.blobSigma) { nP++; rejP += rej; }
                    else if (!polluted || d > 3 * v.blobSigma) { nC++; rejC += rej; }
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

// ---- the pose's covariance (solvePnPWeightedEx) judged by coverage

//! whitened pose error e^T C^-1 e, e = (rvec - truth, tvec - truth)
double whitenedPoseError(const Mat& r, const Mat& t, const Mat& rTrue, const Mat& tTrue, const Mat& C)
{
    return subpix_pose_views::whitenedPoseError(Vec3d(r.ptr<double>()), Vec3d(t.ptr<double>()),
                                                Vec3d(rTrue.ptr<double>()), Vec3d(tTrue.ptr<double>()), C);
}

//! the covariance users form for cv::solvePnP: s^2 (J^T J)^-1, J from cv::projectPoints, s^2 the
//! reprojection residual's variance over its 2n - 6 degrees of freedom
Mat opencvPoseCovariance(const std::vector<Point3f>& obj, const std::vector<Point2f>& img, const Mat& K, const Mat& r, const Mat& t)
{
    std::vector<Point2f> proj;
    Mat J;
    projectPoints(obj, r, t, K, noArray(), proj, J);
    double ss = 0;
    for (size_t i = 0; i < img.size(); i++) ss += sqr(proj[i].x - img[i].x) + sqr(proj[i].y - img[i].y);
    const Mat Jp = J.colRange(0, 6);
    return Mat((ss / (2.0 * img.size() - 6)) * (Jp.t() * Jp).inv(DECOMP_SVD));
}

struct Coverage
{
    std::vector<double> d2, factor;
    int failed = 0;
    void add(double d) { d2.push_back(d); }
    void add(double d, double f) { d2.push_back(d); factor.push_back(f); }
    std::string row(const std::string& name) const
    {
        double mean = 0; int beyond = 0;
        for (double d : d2) { mean += d / d2.size(); beyond += d > 16.8119; }  // chi-square(6) 99 % point
        return format("| %s | %d | %.2f | %.1f %% | %s | %d |\n", name.c_str(), (int)d2.size(), mean,
                      100.0 * beyond / std::max<size_t>(1, d2.size()), factor.empty() ? "–" : format("%.2f", medianOf(factor)).c_str(), failed);
    }
};

std::string poseCovariance(int trials)
{
    std::ostringstream o;
    o << header("The pose's covariance (solvePnPWeightedEx) on rendered and synthetic views",
                "subpix_bench posecov --trials " + std::to_string(trials));
    o << "Coverage of the 6×6 covariance C of (rvec, tvec): the whitened pose error eᵀC⁻¹e, e = (rvec − truth, tvec − truth), "
         "is χ² with 6 degrees of freedom when C is right: mean 6 (target 6 ± 15 %), 1 % beyond its 99 % point 16.81. "
         "Rendered: the `pose` protocol (9×6 boards, f = 3500 px, PSF σ = 1 px, σ_n = 2, 8-bit, rendered at 8×8 samples per pixel: at pose.md's 4×4 "
         "the samples' staircase moved the corners by about their own noise (commit 0dbd69e: means 6.83 and 7.48, "
         "median factors 1.34 and 1.21); polluted: a bright blob on "
         "a random corner), corners from cornerSubPixModelEx, their 2×2 covariances (CORNER_COL_COV_XX..YY) as weights, "
         "zero for the corners cornerWeights' boxplot rejects. OpenCV's recipe: cv::cornerSubPix → cv::solvePnP (ITERATIVE) "
         "and s²(JᵀJ)⁻¹ with J from cv::projectPoints and s² the reprojection residual over 2n − 6. Synthetic: 9×6 points "
         "of a 30 mm grid at rotations U(−1, 1) rad per axis and 0.8–1.6 m, f = 800 px, per-point anisotropic Gaussian "
         "noise (axes U(0.1, 0.6) px, random orientation) given exactly, nine times too small, or as unit weights "
         "(isotropic 0.3 px); outliers: every tenth point moved by U(−6, 6) px and given zero weight. "
         "Factor: the median varianceFactor χ²/(2m − 6) (with covariances the pose's C is scaled by it only where the "
         "residual's χ² lies beyond its 99 % point). " << trials << " views per row.\n\n";
    o << "| views, weights | views | mean eᵀC⁻¹e | beyond the 99 % point | factor | failed |\n|---|---|---|---|---|---|\n";
    for (int polluted = 0; polluted < 2; polluted++)
    {
        RNG rng(777 + polluted);
        Coverage model, ocv;
        for (int k = 0; k < trials; k++)
        {
            const PoseView v(Size(9, 6), polluted != 0, rng, 8);
            std::vector<Point2f> ca = v.init, cb = v.init;
            cornerSubPix(v.img, ca, Size(v.win, v.win), Size(-1, -1), kCrit);
            Mat r1, t1;
            if (solvePnP(v.obj, ca, v.Kroi, noArray(), r1, t1, false, SOLVEPNP_ITERATIVE))
                ocv.add(whitenedPoseError(r1, t1, v.rvec, v.tvec, opencvPoseCovariance(v.obj, ca, v.Kroi, r1, t1)));
            else
                ocv.failed++;
            Mat res, w;
            CornerModelParams prm;
            prm.correlatedNoise = true;  // (the corners' covariance with the noise's correlation)
            cornerSubPixModelEx(v.img, cb, Size(v.win, v.win), Size(-1, -1), kCrit, res, prm);
            cornerWeights(res, w);
            Mat cov(res.rows, 4, CV_64F, Scalar(0));
            for (int i = 0; i < res.rows; i++)
                if (w.at<double>(i) > 0)
                {
                    cov.at<double>(i, 0) = res.at<double>(i, CORNER_COL_COV_XX);
                    cov.at<double>(i, 1) = cov.at<double>(i, 2) = res.at<double>(i, CORNER_COL_COV_XY);
                    cov.at<double>(i, 3) = res.at<double>(i, CORNER_COL_COV_YY);
                }
            Mat r2, t2, C;
            double f = 0;
            if (solvePnPWeightedEx(v.obj, cb, v.Kroi, noArray(), cov, r2, t2, C, f))
                model.add(whitenedPoseError(r2, t2, v.rvec, v.tvec, C), f);
            else
                model.failed++;
        }
        const std::string what = polluted ? "rendered, polluted" : "rendered, clean";
        o << ocv.row(what + ": OpenCV's recipe (cornerSubPix, solvePnP, s²(JᵀJ)⁻¹)");
        o << model.row(what + ": cornerSubPixModelEx covariances, boxplot rejects at 0 → solvePnPWeightedEx");
        std::cerr << "." << std::flush;
    }
    const Matx33d K(800, 0, 320, 0, 810, 240, 0, 0, 1);
    const char* names[] = {"synthetic: covariances exact", "synthetic: covariances nine times too small",
                           "synthetic: unit weights", "synthetic: 10 % outliers at zero weight"};
    for (int given = 0; given < 4; given++)
    {
        RNG rng(900 + given);
        Coverage c;
        for (int k = 0; k < trials; k++)
        {
            const subpix_pose_views::NoisyView v = subpix_pose_views::noisyView(rng, K, (subpix_pose_views::Given)given);
            Vec3d r, t;
            Mat C;
            double f = 0;
            if (!solvePnPWeightedEx(v.obj, v.img, K, noArray(), v.cov, r, t, C, f))
                c.failed++;
            else if (given == subpix_pose_views::UNIT_WEIGHTS)  // (a unit weight's factor has the object points' unit: not shown)
                c.add(subpix_pose_views::whitenedPoseError(r, t, v.rvec, v.tvec, C));
            else
                c.add(subpix_pose_views::whitenedPoseError(r, t, v.rvec, v.tvec, C), f);
        }
        o << c.row(names[given]);
    }
    std::cerr << "\n";
    return o.str();
}

} // namespace bench
