// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The benchmark study's shared parts (bench_common.hpp).
#include "bench_common.hpp"
#include <cstdlib>

namespace bench {

const char* const kMethodName[M_WITH_LENS] = {"cv::cornerSubPix", "cornerSubPixModel EXACT", "cornerSubPixModel TANH",
                                        "EXACT + curvedEdges", "cornerSubPixModel + lens"};

const Diagnostics& diagnostics()
{
    static const Diagnostics d = [] {
        Diagnostics r;
        if (const char* s = std::getenv("SUBPIX_BENCH_SUPERSAMPLE")) r.supersample = std::atoi(s);
        if (const char* s = std::getenv("SUBPIX_BENCH_QUADRATURE")) r.quadrature = std::atoi(s);
        r.verbose = std::getenv("SUBPIX_BENCH_VERBOSE") != 0;
        r.iterations = std::getenv("SUBPIX_BENCH_ITERS") != 0;
        return r;
    }();
    return d;
}

Mat cameraMatrix() { return (Mat_<double>(3, 3) << kF, 0, kCx, 0, kF, kCy, 0, 0, 1); }

Matx33d eulerToR(double yaw, double pitch, double roll)
{
    const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
    const double cr = std::cos(roll), sr = std::sin(roll);
    const Matx33d Rz(cy, -sy, 0, sy, cy, 0, 0, 0, 1), Ry(cp, 0, sp, 0, 1, 0, -sp, 0, cp), Rx(1, 0, 0, 0, cr, -sr, 0, sr, cr);
    return Rz * Ry * Rx;
}

Camera paperCamera(const Mat& dist) { Camera c; c.K = cameraMatrix(); c.dist = dist; return c; }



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

//! what the sensor and the camera's processing make of the render f (float gray levels): noise of
//! std noise, 8-bit quantisation, and cond's sensor and codec (Poisson, Bayer, sharpening, JPEG)
void sensorImage(RNG& rng, const Mat& f0, double noise, const Condition* cond, Mat& image)
{
    const int kind = cond ? cond->kind : (int)C_IDEAL;
    Mat f = f0.clone();
    Mat n(f.size(), CV_32F);
    rng.fill(n, RNG::NORMAL, 0, noise);
    if (kind == C_POISSON)
    {
        // signal-dependent (shot) noise plus read noise: variance r^2 + k g, noise at gray level 128
        const double r = cond->amount * noise, k = (noise * noise - r * r) / 128.0;
        for (int y = 0; y < f.rows; y++)
            for (int x = 0; x < f.cols; x++)
                n.at<float>(y, x) *= (float)(std::sqrt(r * r + k * std::max(0.f, f.at<float>(y, x))) / noise);
    }
    if (kind == C_BAYER)
    {
        // a colour sensor behind a BGGR mosaic: each pixel sees one channel (sensitivities B 0.6,
        // G 1, R 0.75 of a gray scene), its own noise, 8 bits; demosaiced by cv::cvtColor, white
        // balanced, converted to gray (0.114 B + 0.587 G + 0.299 R), 8 bits (and JPEG at amount)
        const double sens[3] = {0.6, 1.0, 0.75};
        Mat raw(f.size(), CV_8U);
        for (int y = 0; y < f.rows; y++)
            for (int x = 0; x < f.cols; x++)
            {
                const int ch = (y % 2 == 0 && x % 2 == 0) ? 0 : (y % 2 == 1 && x % 2 == 1) ? 2 : 1;  // BG / GR rows
                raw.at<uchar>(y, x) = saturate_cast<uchar>(f.at<float>(y, x) * sens[ch] + n.at<float>(y, x));
            }
        Mat bgr, gray(f.size(), CV_32F);
        cvtColor(raw, bgr, COLOR_BayerRG2BGR);  // (OpenCV's code for the BGGR pattern)
        for (int y = 0; y < f.rows; y++)
            for (int x = 0; x < f.cols; x++)
            {
                const Vec3b p = bgr.at<Vec3b>(y, x);
                gray.at<float>(y, x) = (float)(0.114 * p[0] / sens[0] + 0.587 * p[1] / sens[1] + 0.299 * p[2] / sens[2]);
            }
        gray.convertTo(image, CV_8U);
    }
    else
    {
        f += n;
        f.convertTo(image, CV_8U);
    }
    if (kind == C_SHARPEN)
    {
        // in-camera sharpening after the sensor: unsharp mask g + amount (g - G_1px * g)
        Mat g, b;
        image.convertTo(g, CV_32F);
        GaussianBlur(g, b, Size(0, 0), 1.0);
        Mat(g + cond->amount * (g - b)).convertTo(image, CV_8U);
    }
    if (kind == C_JPEG || (kind == C_BAYER && cond->amount > 0))
    {
        std::vector<uchar> buf;
        imencode(".jpg", image, buf, {IMWRITE_JPEG_QUALITY, (int)cond->amount});
        image = imdecode(buf, IMREAD_GRAYSCALE);
    }
}

//! the rest of a trial once the pose and the corner (i, j) are drawn: the corner and its true edge
//! directions, gray levels, the render of the patch around it, noise, quantisation, initial corner;
//! false when the pose is outside the protocol (shear, image border). cond: the robustness study's
//! condition applied to the render (light, optics) and to the 8-bit image (clipping, JPEG).
bool finishTrial(RNG& rng, const Camera& cam, const Mat& rvec, const Mat& tvec, Size board, int i, int j, bool lCorner,
                 double psf, double noise, Trial& tr, const Condition* cond)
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
        renderChessboard(f, roi, cam.K, cam.dist, rvec, tvec, board, kSquare, tr.gMin, tr.gMax, psf, diagnostics().supersample > 0 ? diagnostics().supersample : 16, cam.fisheye);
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
    tr.scene = f;
    sensorImage(rng, f, noise, cond, tr.image);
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
Trial makeTrial(RNG& rng, double psf, double noise, const Mat& dist, const Vec3d* fixedT, bool lCorner,
                const Condition* cond)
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
double crlb(const Trial& tr, double psf, double noise, bool curved, int win, bool planes, bool censored, Matx22d* cov)
{
    const Point c(cvRound(tr.init.x), cvRound(tr.init.y));
    // X: the quadrant ccw from alpha to beta is dark, lambda = (gMax - gMin)/2; L: the wedge is dark
    const double gain = tr.lCorner ? 0.5 * (tr.gMin - tr.gMax) : 0.5 * (tr.gMax - tr.gMin);
    CornerModelParams prm;
    prm.cornerType = tr.lCorner ? CORNER_TYPE_L : CORNER_TYPE_X;
    prm.curvedEdges = curved;
    prm.illumination = planes ? CORNER_LIGHT_PLANES : CORNER_LIGHT_UNIFORM;
    prm.pixelQuadrature = 4;  // the renders are pixel-integrated
    if (censored) { prm.censorClipped = true; prm.clipLow = 0.5; prm.clipHigh = 254.5; }
    Mat C;
    const double b = cornerPositionCRLB(Point2d(tr.truth.x - c.x, tr.truth.y - c.y), tr.alpha, tr.beta, std::max(psf, 0.05),
                                        gain, 0.5 * (tr.gMax + tr.gMin), std::sqrt(noise * noise + 1.0 / 12), Size(win, win), prm, C);
    if (cov) *cov = C.empty() ? Matx22d() : Matx22d(C);
    return b;
}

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
bool refine(Method m, const Trial& tr, Point2d& out, bool threads)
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
        if (diagnostics().quadrature > 0) prm.pixelQuadrature = diagnostics().quadrature;
        Mat res;
        cornerSubPixModelEx(tr.image, c, Size(kWin, kWin), Size(-1, -1), kCrit, res, prm);
        ok = res.at<double>(0, CORNER_COL_STATUS) < CORNER_FAILED;
        if (!ok && diagnostics().verbose) std::cerr << "status " << res.row(0) << "\n";
        if (diagnostics().iterations) std::cerr << "iters " << m << " " << res.at<double>(0, CORNER_COL_ITERATIONS) << "\n";
    }
    out = Point2d(c[0].x, c[0].y);
    return ok;
}

//! the paper's camera with distortion dist (board centre at *t, or random)
void runCell(RNG& rng, int trials, double psf, double noise, const Mat& dist, const Vec3d* t, Stats* st, double& crlbRms,
             double* crlbCurvedRms, int methods)
{
    runTrials(trials, psf, noise, methods, [&]() { return makeTrial(rng, psf, noise, dist, t); }, st, crlbRms, crlbCurvedRms);
}

std::string header(const std::string& title, const std::string& cmd)
{
    std::ostringstream o;
    o << "### " << title << "\n\nRegenerate: `" << cmd << "`\n\n";
    return o.str();
}

double medianOf(std::vector<double> v) { std::sort(v.begin(), v.end()); return v[v.size() / 2]; }

double pct(std::vector<double> v, double p)
{
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, (size_t)std::floor(p * (v.size() - 1) + 0.5))];
}

double gaussianTail(const Matx22d& C, double r)
{
    const double det = cv::determinant(C);
    if (!(C(0, 0) > 0 && det > 0)) return 0;
    // in polar coordinates the radial integral is closed: P = 1 / (2 pi sqrt(det)) * integral over theta of
    // exp(-r^2 q / 2) / q, q = u^T C^-1 u for the unit direction u (midpoint rule: the integrand is smooth and periodic)
    const Matx22d Ci = C.inv();
    const int kSteps = 720;
    double p = 0;
    for (int k = 0; k < kSteps; k++)
    {
        const double t = (k + 0.5) * 2 * CV_PI / kSteps, u = std::cos(t), v = std::sin(t);
        const double q = Ci(0, 0) * u * u + 2 * Ci(0, 1) * u * v + Ci(1, 1) * v * v;
        p += std::exp(-0.5 * r * r * q) / q;
    }
    return p / (kSteps * std::sqrt(det));
}

Vec2d bootstrap95(int n, const std::function<double(const std::vector<int>&)>& stat)
{
    const int kResamples = 2000;
    RNG rng(20261218);
    std::vector<double> s(kResamples);
    std::vector<int> idx(n);
    for (double& v : s)
    {
        for (int& i : idx) i = rng.uniform(0, n);
        v = stat(idx);
    }
    return Vec2d(pct(s, 0.025), pct(s, 0.975));
}

double rmsError(const std::vector<Point2f>& a, const std::vector<Point2f>& truth, Point2f shift)
{
    double s = 0;
    for (size_t i = 0; i < a.size(); i++) { const Point2f d = a[i] + shift - truth[i]; s += d.dot(d); }
    return std::sqrt(s / std::max<size_t>(1, a.size()));
}

} // namespace bench
