// ArUco markers and ChArUco boards rendered exactly (cv::renderPlanarTarget): the corner error of
// OpenCV's marker detector with each of its corner refinements, of the ChArUco detector's own
// refinement, and of cornerSubPixModel started from their unrefined corners, on the same images.
#include "bench_markers.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/subpix.hpp>
#ifdef SUBPIX_HAVE_ARUCO
#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#endif

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>

using namespace cv;

#ifndef SUBPIX_HAVE_ARUCO
std::string markerStudy(int) { return "### ArUco and ChArUco\n\nNot built: OpenCV's aruco module was not found.\n"; }
#else
namespace {

const double kF = 2000;            // px
const Size kImage(1600, 1200);
const TermCriteria kCrit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
const int kWin = 5;                // ArUco's cornerRefinementWinSize default, for every method
const int kWinLarge = 10;          // a window within the marker's border cell (14-19 px here)

Mat camera() { Mat K = Mat::eye(3, 3, CV_64F); K.at<double>(0, 0) = K.at<double>(1, 1) = kF;
               K.at<double>(0, 2) = kImage.width / 2.0; K.at<double>(1, 2) = kImage.height / 2.0; return K; }

//! errors of one method: per corner, against the truth. A method whose corners are off by a
//! constant half pixel (another pixel-centre convention) is compared after removing that half
//! pixel: the convention is the mean error over all its corners rounded to a multiple of 0.5 px.
struct Errors
{
    std::vector<Point2d> vec;
    int missed = 0;
    void add(Point2d e) { vec.push_back(e); }
    std::string row() const
    {
        double mx = 0, my = 0;
        for (const Point2d& e : vec) { mx += e.x; my += e.y; }
        const size_t all = std::max(vec.size(), (size_t)1);
        const Point2d conv(std::round(2 * mx / all) / 2, std::round(2 * my / all) / 2);
        std::vector<double> r;
        double bx = 0, by = 0;
        int fail = 0;
        for (const Point2d& e : vec)
        {
            const Point2d d = e - conv;
            if (std::hypot(d.x, d.y) > 0.5) { fail++; continue; }
            r.push_back(std::hypot(d.x, d.y)); bx += d.x; by += d.y;
        }
        std::sort(r.begin(), r.end());
        double s2 = 0;
        for (double x : r) s2 += x * x;
        const size_t n = r.size();
        char buf[200];
        if (n == 0) snprintf(buf, sizeof(buf), "– | – | (%+.1f, %+.1f) | – | %d | %d", conv.x, conv.y, fail, missed);
        else snprintf(buf, sizeof(buf), "%.4f | %.4f | (%+.1f, %+.1f) | (%+.3f, %+.3f) | %d | %d", std::sqrt(s2 / n),
                      r[std::min(n - 1, (size_t)(0.95 * n))], conv.x, conv.y, bx / n, by / n, fail, missed);
        return buf;
    }
};

//! a random pose of a target of the given size (mm) centred in front of the camera, and a render
struct View { Mat image, rvec, tvec; };
//! (the target's white at gMax, the ground around it too; clipped at 255 by the 8 bits)
//! a random pose of the pattern (cell size cell) that keeps it and 20 px around it in the image;
//! that roi
Rect drawPose(RNG& rng, const Mat& pattern, double cell, View& v)
{
    const double w = pattern.cols * cell, h = pattern.rows * cell;
    for (;;)
    {
        Vec3d r(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-CV_PI, CV_PI));
        Mat R; Rodrigues(Mat(r), R);
        const Vec3d c(rng.uniform(-30.0, 30.0), rng.uniform(-30.0, 30.0), rng.uniform(550.0, 700.0));
        const Mat t = Mat(c) - R * Mat(Vec3d(w / 2, h / 2, 0));
        std::vector<Point3d> box = {Point3d(0, 0, 0), Point3d(w, 0, 0), Point3d(w, h, 0), Point3d(0, h, 0)};
        std::vector<Point2d> img;
        projectPoints(box, Mat(r), t, camera(), noArray(), img);
        const Rect roi = boundingRect(std::vector<Point2f>(img.begin(), img.end())) + Size(40, 40) - Point(20, 20);
        if ((roi & Rect(Point(), kImage)) != roi) continue;
        v.rvec = Mat(r); v.tvec = t;
        return roi;
    }
}

//! a view of the pattern (black 30, white gMax) at a random pose, 8x8 supersampling, noise, 8 bits
View renderView(RNG& rng, const Mat& pattern, double cell, double psf, double noise, double gMax = 220)
{
    View v;
    const Rect roi = drawPose(rng, pattern, cell, v);
    Mat f, full(kImage, CV_32F, Scalar(gMax));
    renderPlanarTarget(f, roi, camera(), noArray(), v.rvec, v.tvec, pattern, cell, 30, gMax, psf, 8);
    f.copyTo(full(roi));
    Mat n(full.size(), CV_32F);
    rng.fill(n, RNG::NORMAL, 0, noise);
    Mat(full + n).convertTo(v.image, CV_8U);
    return v;
}

//! renderView's view at each white level of grounds (the same pose and noise), rendered once at
//! 16x16 supersampling: at 8x8 the staircase of the supersamples leaves 0.1-0.2 % of the contrast,
//! which an edge seen only in the tail of its step (a ground far beyond the clip) turns into a
//! corner 0.13 px off without noise (ground 1000: 0.003 px at 16x16)
std::vector<View> renderViews(RNG& rng, const Mat& pattern, double cell, double psf, double noise,
                              const std::vector<double>& grounds)
{
    View v;
    const Rect roi = drawPose(rng, pattern, cell, v);
    Mat f, unit(kImage, CV_32F, Scalar(1));  // (black 0, white 1: the render is linear in the levels)
    renderPlanarTarget(f, roi, camera(), noArray(), v.rvec, v.tvec, pattern, cell, 0, 1, psf, 16);
    f.copyTo(unit(roi));
    Mat n(unit.size(), CV_32F);
    rng.fill(n, RNG::NORMAL, 0, noise);
    std::vector<View> views;
    for (double g : grounds)
    {
        View w = v;
        Mat(30 + (g - 30) * unit + n).convertTo(w.image, CV_8U);
        views.push_back(w);
    }
    return views;
}

Point2d project(const View& v, Point3d X)
{
    std::vector<Point2d> p;
    projectPoints(std::vector<Point3d>(1, X), v.rvec, v.tvec, camera(), noArray(), p);
    return p[0];
}

// ---- four markers (DICT_4X4_50, ids 0..3; 6 cells each with the border, 2-cell gaps and margin)
const int kMarkerCells = 6, kGap = 2;
const double kMarkerCell = 5.0;  // mm: 30 mm markers

Mat markerPattern(const Ptr<aruco::Dictionary>& dict, std::vector<Point>& origins)
{
    const int n = 2 * kMarkerCells + 3 * kGap;
    Mat p(n, n, CV_8U, Scalar(255));
    origins.clear();
    for (int id = 0; id < 4; id++)
    {
        const Point o(kGap + (id % 2) * (kMarkerCells + kGap), kGap + (id / 2) * (kMarkerCells + kGap));
        Mat m;
        aruco::drawMarker(dict, id, kMarkerCells, m, 1);
        m.copyTo(p(Rect(o, Size(kMarkerCells, kMarkerCells))));
        origins.push_back(o);
    }
    return p;
}

//! the true corners of the markers at origins in the view, ids 0..3, each clockwise from the
//! top-left of the marker image
std::vector<Point2d> markerCorners(const View& v, const std::vector<Point>& origins)
{
    std::vector<Point2d> truth;
    for (const Point& c : origins)
        for (Point d : {Point(0, 0), Point(kMarkerCells, 0), Point(kMarkerCells, kMarkerCells), Point(0, kMarkerCells)})
            truth.push_back(project(v, Point3d((c.x + d.x) * kMarkerCell, (c.y + d.y) * kMarkerCell, 0)));
    return truth;
}

const char* kRefineName[] = {"CORNER_REFINE_NONE", "CORNER_REFINE_SUBPIX", "CORNER_REFINE_CONTOUR", "CORNER_REFINE_APRILTAG"};

std::string markerTable(int trials)
{
    const Ptr<aruco::Dictionary> dict = aruco::getPredefinedDictionary(aruco::DICT_4X4_50);
    std::vector<Point> origins;
    const Mat pattern = markerPattern(dict, origins);
    std::ostringstream o;
    o << "#### ArUco marker corners\n\nFour DICT_4X4_50 markers of 30 mm (6 × 5 mm cells with the border) on a white target, "
         "f = " << kF << " px at 550–700 mm (about 100 px per marker), random tilt up to ±34° and any roll, rendered by "
         "cv::renderPlanarTarget (8×8 supersampling, Gaussian PSF σ_f, pixel integration), noise σ_n, 8 bits; " << trials
      << " views per row. cv::aruco::detectMarkers with each corner refinement (defaults: window 5, 30 iterations, 0.1 "
         "accuracy), and with CORNER_REFINE_NONE followed by cv::cornerSubPix or cornerSubPixModel (window 11×11, winSize 5, "
         "eps 1e-4, 100 iterations; and cornerSubPixModel with winSize 10, a window that stays within the marker's "
         "black border cell), or by cornerSubPixQuad (each marker's four edges fitted whole, the pixels within 5 px of "
         "an edge and 3σ + 1 px from the others; the same criteria). Error of each detected corner from the truth in px, after removing the method's pixel-centre "
         "convention (its mean error over all corners rounded to a multiple of 0.5 px; OpenCV's is pixel centres at "
         "integers, the renderer's): RMS, p95, the mean error vector left, corners > 0.5 px off (fail, left out of RMS "
         "and p95) and corners not detected (missed).\n\n"
         "| σ_f | σ_n | method | RMS | p95 | convention | mean (dx, dy) | fail | missed |\n|---|---|---|---|---|---|---|---|---|\n";
    RNG rng(424242);
    for (const Vec2d cond : {Vec2d(1.0, 2), Vec2d(1.5, 5), Vec2d(1.5, 10)})
    {
        Errors e[8];
        for (int k = 0; k < trials; k++)
        {
            const View v = renderView(rng, pattern, kMarkerCell, cond[0], cond[1]);
            const std::vector<Point2d> truth = markerCorners(v, origins);
            for (int m = 0; m < 8; m++)
            {
                Ptr<aruco::DetectorParameters> prm = aruco::DetectorParameters::create();
                prm->cornerRefinementMethod = m < 4 ? m : aruco::CORNER_REFINE_NONE;
                std::vector<std::vector<Point2f> > corners;
                std::vector<int> ids;
                aruco::detectMarkers(v.image, dict, corners, ids, prm);
                for (size_t i = 0; i < corners.size(); i++)
                {
                    if (m == 4) cornerSubPix(v.image, corners[i], Size(kWin, kWin), Size(-1, -1), kCrit);
                    if (m == 5) cornerSubPixModel(v.image, corners[i], Size(kWin, kWin), Size(-1, -1), kCrit);
                    if (m == 6) cornerSubPixModel(v.image, corners[i], Size(kWinLarge, kWinLarge), Size(-1, -1), kCrit);
                    if (m == 7) cornerSubPixQuad(v.image, corners[i], kWin, kCrit);
                }
                std::map<int, int> found;
                for (size_t i = 0; i < ids.size(); i++) found[ids[i]] = (int)i;
                for (int id = 0; id < 4; id++)
                {
                    if (!found.count(id)) { e[m].missed += 4; continue; }
                    for (int c = 0; c < 4; c++)
                        e[m].add(Point2d(corners[found[id]][c]) - truth[4 * id + c]);
                }
            }
        }
        const char* names[8] = {kRefineName[0], kRefineName[1], kRefineName[2], kRefineName[3],
                                "NONE + cv::cornerSubPix", "NONE + cornerSubPixModel", "NONE + cornerSubPixModel, window 21×21", "NONE + cornerSubPixQuad"};
        for (int m = 0; m < 8; m++)
            o << "| " << cond[0] << " | " << cond[1] << " | " << names[m] << " | " << e[m].row() << " |\n";
        std::cerr << "." << std::flush;
    }
    return o.str();
}

// ---- the markers on an overexposed ground: the outer corners are L-corners whose bright side is
// clipped; a model fit there must be right or say it is not (its status, or its covariance)
const double kGrounds[] = {300, 400, 600, 1000, 2500};
const int kClipWins[] = {5, 7, 11, 15};
//! a fit is "off" when it is more than this (px) and more than kOffDeviations of its own standard
//! deviations from the truth: a wrong answer that neither its status nor its covariance tells
const double kOffPx = 0.5, kOffDeviations = 4;

//! the RMS of the errors within kOffPx and the count beyond it
struct ErrorSum
{
    double s2 = 0;
    int n = 0, fail = 0;
    void add(double e) { if (e > kOffPx) fail++; else { s2 += e * e; n++; } }
    std::string rms() const { char b[40]; snprintf(b, sizeof(b), "%.4f | %d", n ? std::sqrt(s2 / n) : 0.0, fail); return b; }
};

std::string overexposedTable(int trials)
{
    const Ptr<aruco::Dictionary> dict = aruco::getPredefinedDictionary(aruco::DICT_4X4_50);
    std::vector<Point> origins;
    const Mat pattern = markerPattern(dict, origins);
    const double psf = 1.5, noise = 2;
    std::ostringstream o;
    o << "#### Marker corners on an overexposed ground\n\nThe four markers above, their white (the ground and the bits) "
         "rendered at 300–2500 gray levels and clipped at 255 by the 8 bits (black 30, σ_f = " << psf << " px, σ_n = " << noise
      << ", 16×16 supersampling: at 8×8 the supersamples' staircase leaves 0.1–0.2 % of the contrast, which an edge seen only in "
         "the tail of its step turns into a corner 0.13 px off without noise); " << trials << " views, the same views, poses and "
         "noise for every ground and winSize. The 16 outer corners (L-corners whose bright "
         "side is clipped) from the truth + U(−1, 1) px, refined by cv::cornerSubPix and by cornerSubPixModelEx (default "
         "parameters, eps 1e-4, 100 iterations). RMS of the errors within 0.5 px, and fail: the corners beyond; for "
         "cornerSubPixModel the drop-in's output, whatever its status. Of its corners: model fits (a status below "
         "CORNER_FAILED, an X- or L-model), of them off (more than 0.5 px and more than 4 of their own standard deviations, "
         "CORNER_COL_COV_*, from the truth: a wrong answer that neither status nor covariance tells) and the largest "
         "model-fit error; the gradient fallback (CORNER_GRADIENT, cv::cornerSubPix's point); kept (a failure status, the "
         "input kept).\n\n"
         "| ground | winSize | cv::cornerSubPix RMS | fail | cornerSubPixModel RMS | fail | model fits | off | largest model-fit error | gradient fallback | kept |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|\n";
    // (the same views for every ground: one render per view)
    const std::vector<double> grounds(std::begin(kGrounds), std::end(kGrounds));
    std::vector<std::vector<View> > views;  // [trial][ground]
    std::vector<std::vector<Point2d> > truths;
    std::vector<std::vector<Point2f> > starts;
    RNG rng(515151);
    for (int k = 0; k < trials; k++)
    {
        views.push_back(renderViews(rng, pattern, kMarkerCell, psf, noise, grounds));
        const std::vector<Point2d> t = markerCorners(views.back()[0], origins);
        std::vector<Point2f> c0;
        for (const Point2d& p : t)
        {
            const double dy = rng.uniform(-1.0, 1.0), dx = rng.uniform(-1.0, 1.0);  // (y first: the tables' draws)
            c0.push_back(Point2f((float)(p.x + dx), (float)(p.y + dy)));
        }
        truths.push_back(t);
        starts.push_back(c0);
    }
    for (size_t gi = 0; gi < grounds.size(); gi++)
    {
        const double ground = grounds[gi];
        for (int win : kClipWins)
        {
            ErrorSum csp, model;
            int fits = 0, off = 0, gradient = 0, kept = 0;
            double largest = 0;
            for (int k = 0; k < trials; k++)
            {
                const Mat& image = views[k][gi].image;
                std::vector<Point2f> a = starts[k], b = starts[k];
                cornerSubPix(image, a, Size(win, win), Size(-1, -1), kCrit);
                Mat res;
                cornerSubPixModelEx(image, b, Size(win, win), Size(-1, -1), kCrit, res);
                for (size_t i = 0; i < a.size(); i++)
                {
                    const Point2d t = truths[k][i];
                    csp.add(std::hypot(a[i].x - t.x, a[i].y - t.y));
                    const double e = std::hypot(b[i].x - t.x, b[i].y - t.y);
                    model.add(e);
                    const int st = (int)res.at<double>((int)i, CORNER_COL_STATUS);
                    if (st >= CORNER_FAILED) { kept++; continue; }
                    if (res.at<double>((int)i, CORNER_COL_TYPE) == CORNER_TYPE_GRADIENT) { gradient++; continue; }
                    fits++;
                    largest = std::max(largest, e);
                    const double sd = std::sqrt(res.at<double>((int)i, CORNER_COL_COV_XX) + res.at<double>((int)i, CORNER_COL_COV_YY));
                    off += e > kOffPx && e > kOffDeviations * sd;
                }
            }
            char buf[200];
            snprintf(buf, sizeof(buf), "| %.0f | %d | %s | %s | %d | %d | %.2f | %d | %d |\n", ground, win, csp.rms().c_str(),
                     model.rms().c_str(), fits, off, largest, gradient, kept);
            o << buf;
        }
        std::cerr << "." << std::flush;
    }
    return o.str();
}

// ---- a ChArUco board: 6 x 5 squares of 8 cells, markers of 6 cells (DICT_4X4_50), 4 mm cells
const Size kSquares(6, 5);
const int kSquareCells = 8;
const double kCharucoCell = 4.0;  // mm: 32 mm squares, 24 mm markers

std::string charucoTable(int trials)
{
    const Ptr<aruco::Dictionary> dict = aruco::getPredefinedDictionary(aruco::DICT_4X4_50);
    const Ptr<aruco::CharucoBoard> board = aruco::CharucoBoard::create(kSquares.width, kSquares.height,
        (float)(kSquareCells * kCharucoCell), (float)((kSquareCells - 2) * kCharucoCell), dict);
    Mat pattern;
    board->draw(Size(kSquares.width * kSquareCells, kSquares.height * kSquareCells), pattern, 0, 1);
    std::ostringstream o;
    o << "#### ChArUco inner corners\n\nA 6×5-square ChArUco board (32 mm squares, 24 mm DICT_4X4_50 markers, drawn by "
         "cv::aruco::CharucoBoard::draw at one pixel per 4 mm cell and rendered by cv::renderPlanarTarget), the views and "
         "conditions above; " << trials << " views per row. Markers by cv::aruco::detectMarkers (CORNER_REFINE_NONE), the 20 "
         "inner corners by cv::aruco::interpolateCornersCharuco (its own cv::cornerSubPix refinement), then cv::cornerSubPix "
         "or cornerSubPixModel from those corners (window 5, eps 1e-4, 100 iterations). Columns as above; missed: inner "
         "corners not returned.\n\n"
         "| σ_f | σ_n | method | RMS | p95 | convention | mean (dx, dy) | fail | missed |\n|---|---|---|---|---|---|---|---|---|\n";
    RNG rng(777);
    const int nCorners = (int)board->chessboardCorners.size();
    for (const Vec2d cond : {Vec2d(1.0, 2), Vec2d(1.5, 5), Vec2d(1.5, 10)})
    {
        Errors e[3];
        for (int k = 0; k < trials; k++)
        {
            const View v = renderView(rng, pattern, kCharucoCell, cond[0], cond[1]);
            std::vector<std::vector<Point2f> > markers;
            std::vector<int> ids;
            aruco::detectMarkers(v.image, dict, markers, ids);
            std::vector<Point2f> cc;
            std::vector<int> cids;
            if (!ids.empty()) aruco::interpolateCornersCharuco(markers, ids, v.image, board, cc, cids);
            for (int m = 0; m < 3; m++)
            {
                std::vector<Point2f> c = cc;
                if (m == 1 && !c.empty()) cornerSubPix(v.image, c, Size(kWin, kWin), Size(-1, -1), kCrit);
                if (m == 2 && !c.empty()) cornerSubPixModel(v.image, c, Size(kWin, kWin), Size(-1, -1), kCrit);
                e[m].missed += nCorners - (int)c.size();
                for (size_t i = 0; i < c.size(); i++)
                {
                    const Point3f X = board->chessboardCorners[cids[i]];
                    e[m].add(Point2d(c[i]) - project(v, Point3d(X.x, X.y, X.z)));
                }
            }
        }
        const char* names[3] = {"interpolateCornersCharuco", "+ cv::cornerSubPix", "+ cornerSubPixModel"};
        for (int m = 0; m < 3; m++)
            o << "| " << cond[0] << " | " << cond[1] << " | " << names[m] << " | " << e[m].row() << " |\n";
        std::cerr << "." << std::flush;
    }
    return o.str();
}

} // namespace

std::string markerStudy(int trials)
{
    std::string s = "### ArUco and ChArUco (rendered exactly)\n\nRegenerate: `subpix_bench markers --trials " +
                    std::to_string(trials) + "`\n\n" + markerTable(trials) + "\n" + charucoTable(trials) + "\n" +
                    overexposedTable(trials);
    std::cerr << "\n";
    return s;
}
#endif
