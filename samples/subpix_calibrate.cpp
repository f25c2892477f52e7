// Calibrates a camera from chessboard photos with several corner refinements and compares them:
// none, cv::cornerSubPix, cornerSubPixModel (exact and tanh models).
//
//   subpix_calibrate [--board 9x6] [--square 1.0] [--win N] [--model standard|rational|fisheye] [--out calib.yml] image...|folder
//
// The model refinements run in rounds: refine, leave out the corners the self-check (cornerWeights)
// rejects, calibrate; then refine again with the calibrated lens (CornerModelParams::cameraMatrix,
// distCoeffs, fisheye) and recalibrate, until the RMS stops falling.
//   subpix_calibrate --charuco [--views N] [--win N] [--out calib.yml]   (rendered ChArUco views)
//   subpix_calibrate --rendered D [--views N] [--supersample S] [--win N] [--out calib.yml]   (rendered
//                    chessboard views, the board D m away: 0.4 gives squares of about 32 px, 1.0 of
//                    about 13 px; S x S points per pixel, 4 by default)
//   --mrcal-corners FILE (chessboards): writes mrcal's corners cache of the cornerSubPixModel EXACT
//                    corners with their weights, and FILE's name with ".cornersubpix" before its
//                    extension for cv::cornerSubPix's (see writeMrcalCorners)
//
// With no images it uses OpenCV's sample photos samples/data/left*.jpg (9x6 board), looked up in
// $SUBPIX_DATA, then in the OpenCV source fetched by scripts/fetch_opencv.sh, and renders views of
// its own when they are not there. Exit codes: 0 all inputs used, 1 fewer than 3 usable views (or
// no output written), 2 bad arguments, 3 some inputs skipped (the others were processed).
#include <opencv2/core.hpp>
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/subpix.hpp>
#include "samples_utility.hpp"
#ifdef SUBPIX_HAVE_ARUCO
#  include <opencv2/aruco.hpp>
#  include <opencv2/aruco/charuco.hpp>
#endif

#if defined(__unix__) || defined(__APPLE__)
#  include <unistd.h>
#endif
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

using namespace cv;

namespace {

std::vector<std::string> defaultImages()
{
    std::vector<std::string> dirs;
    if (const char* d = std::getenv("SUBPIX_DATA")) dirs.push_back(d);  // when set, the only place looked in
    // the OpenCV source that scripts/fetch_opencv.sh put in the cache
    std::vector<std::string> roots;
    if (dirs.empty()) roots.push_back("/var/cache/subpix");
    if (const char* x = std::getenv("XDG_CACHE_HOME")) if (dirs.empty()) roots.push_back(std::string(x) + "/subpix");
    if (const char* h = std::getenv("HOME")) if (dirs.empty()) roots.push_back(std::string(h) + "/.cache/subpix");
    for (const std::string& root : roots)
    {
        if (!utils::fs::isDirectory(root)) continue;
        std::vector<std::string> src;
        utils::fs::glob_relative(root, "opencv-src-*", src, false, true);
        for (const std::string& s : src)
        {
            std::vector<std::string> ver;
            utils::fs::glob_relative(root + "/" + s, "opencv-*", ver, false, true);
            for (const std::string& v : ver) dirs.push_back(root + "/" + s + "/" + v + "/samples/data");
        }
    }
    for (const std::string& d : dirs)
    {
        std::vector<std::string> files;
        for (int i = 1; i <= 14; i++)
        {
            char name[32]; snprintf(name, sizeof(name), "/left%02d.jpg", i);
            if (utils::fs::exists(d + name)) files.push_back(d + name);
        }
        if (!files.empty()) return files;
    }
    return std::vector<std::string>();
}

//! a rendered view with Gaussian noise (seeded), 8 bits, written as dir/prefixNN.png
std::string saveView(const Mat& render, RNG& rng, double noise, const std::string& dir, const char* prefix, int index)
{
    Mat n(render.size(), CV_32F), img;
    rng.fill(n, RNG::NORMAL, 0, noise);
    Mat(render + n).convertTo(img, CV_8U);
    const std::string name = format("%s/%s%02d.png", dir.c_str(), prefix, index);
    imwrite(name, img);
    return name;
}

//! fallback data: views of a board rendered by cv::renderChessboard (640x480, f = 520 px, k1 = -0.25,
//! blur 1 px, noise 2 gray levels, 25 mm squares, the board's centre about depth m away, supersample
//! x supersample points per pixel), written as PNG files into dir
std::vector<std::string> renderViews(const std::string& dir, Size board, int count, double depth = 0.4, int supersample = 4)
{
    // (Matx, not the Mat_ comma initializer: OpenCV 5 has none)
    const Mat K(Matx33d(520, 0, 320, 0, 520, 240, 0, 0, 1));
    const Mat dist(Matx<double, 1, 5>(-0.25, 0.05, 0, 0, 0));
    const Size squares(board.width + 1, board.height + 1);
    RNG rng(2018);
    std::vector<std::string> files;
    utils::fs::createDirectories(dir);
    for (int v = 0; v < count; v++)
    {
        const double rx = rng.uniform(-0.5, 0.5), ry = rng.uniform(-0.5, 0.5), rz = rng.uniform(-0.3, 0.3);
        const Mat rvec(Vec3d(rx, ry, rz));
        const Mat R = [&]() { Mat r; Rodrigues(rvec, r); return r; }();
        // board centre about depth in front of the camera, squares of 25 mm
        const Mat centre(Vec3d(squares.width * 0.0125, squares.height * 0.0125, 0));
        const double tx = rng.uniform(-0.03, 0.03), ty = rng.uniform(-0.03, 0.03), tz = rng.uniform(0.38, 0.45) * (depth / 0.4);
        const Mat tvec = Mat(Vec3d(tx, ty, tz)) - R * centre;
        Mat f;
        renderChessboard(f, Rect(0, 0, 640, 480), K, dist, rvec, tvec, squares, 0.025, 40, 210, 1.0, supersample);
        files.push_back(saveView(f, rng, 2, dir, "rendered", v + 1));
    }
    return files;
}

#ifdef SUBPIX_HAVE_ARUCO
//! the rendered ChArUco target: 8 x 6 squares of 32 mm (8 cells of 4 mm), 24 mm DICT_4X4_50 markers
const int kCharucoSquareCells = 8;
const double kCharucoCell = 0.004;
Ptr<aruco::CharucoBoard> charucoBoard()
{
    return aruco::CharucoBoard::create(8, 6, (float)(kCharucoSquareCells * kCharucoCell),
                                       (float)((kCharucoSquareCells - 2) * kCharucoCell),
                                       aruco::getPredefinedDictionary(aruco::DICT_4X4_50));
}

//! views of the ChArUco board rendered by cv::renderPlanarTarget (the board drawn at one pixel per
//! cell is the pattern; 1280x960, f = 1100 px, k1 = -0.25, blur 1 px, noise 2), PNG files in dir
std::vector<std::string> renderCharucoViews(const std::string& dir, int count)
{
    Mat K = Mat::eye(3, 3, CV_64F);
    K.at<double>(0, 0) = K.at<double>(1, 1) = 1100; K.at<double>(0, 2) = 640; K.at<double>(1, 2) = 480;
    const Mat dist = Mat(Vec<double, 5>(-0.25, 0.05, 0, 0, 0)).t();
    const Ptr<aruco::CharucoBoard> board = charucoBoard();
    const Size squares = board->getChessboardSize();
    Mat pattern;
    board->draw(Size(squares.width * kCharucoSquareCells, squares.height * kCharucoSquareCells), pattern, 0, 1);
    RNG rng(2019);
    std::vector<std::string> files;
    utils::fs::createDirectories(dir);
    for (int v = 0; v < count; v++)
    {
        const Mat rvec = Mat(Vec3d(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(-0.3, 0.3)));
        Mat R; Rodrigues(rvec, R);
        const Vec3d centre(squares.width * 0.016, squares.height * 0.016, 0);
        const Mat tvec = Mat(Vec3d(rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03), rng.uniform(0.4, 0.5))) - R * Mat(centre);
        Mat f;
        renderPlanarTarget(f, Rect(0, 0, 1280, 960), K, dist, rvec, tvec, pattern, kCharucoCell, 40, 210, 1.0, 4);
        files.push_back(saveView(f, rng, 2, dir, "charuco", v + 1));
    }
    return files;
}

//! ChArUco inner corners of one image (markers, then cv::aruco::interpolateCornersCharuco) and their
//! board points; false when fewer than 6 are found
bool detectCharuco(const Mat& img, std::vector<Point2f>& corners, std::vector<Point3f>& obj)
{
    const Ptr<aruco::CharucoBoard> board = charucoBoard();
    std::vector<std::vector<Point2f> > markers;
    std::vector<int> ids, cids;
    aruco::detectMarkers(img, board->dictionary, markers, ids);
    if (ids.empty()) return false;
    aruco::interpolateCornersCharuco(markers, ids, img, board, corners, cids);
    obj.clear();
    for (int id : cids) obj.push_back(board->chessboardCorners[id]);
    return corners.size() >= 6;
}
#endif

//! a ChArUco corner is an eighth of a square from the nearest marker corners (markers of 3/4 square)
const double kCharucoMarginDiv = 8;

struct Method { const char* name; int kind; };  // kind: 0 none, 1 cornerSubPix, 2 exact, 3 tanh, 4 exact + curved edges, 5 findChessboardCornersSB

//! one panel of the residual figure (paper Fig. 11): reprojection residuals of every corner, a
//! circle at the mean error, +-1 px full scale
Mat residualPanel(const std::string& name, const std::vector<Point2d>& res)
{
    const int S = 320;
    const double scale = S / 2.0;  // px of the panel per px of residual (+-1 px)
    Mat panel(S + 40, S, CV_8UC3, Scalar(255, 255, 255));
    const Point c(S / 2, S / 2 + 40);
    line(panel, Point(0, c.y), Point(S, c.y), Scalar(200, 200, 200));
    line(panel, Point(c.x, 40), Point(c.x, S + 40), Scalar(200, 200, 200));
    double mean = 0;
    for (const Point2d& r : res)
    {
        mean += std::hypot(r.x, r.y);
        circle(panel, Point(cvRound(c.x + r.x * scale), cvRound(c.y + r.y * scale)), 1, Scalar(0, 0, 220), FILLED);
    }
    mean /= std::max<size_t>(1, res.size());
    circle(panel, c, cvRound(mean * scale), Scalar(0, 160, 0), 2);
    subpix_samples::drawLabel(panel, name, Point(6, 16), 0.45, Scalar(0, 0, 0));
    subpix_samples::drawLabel(panel, format("mean %.3f px (circle), full scale +-1 px", mean), Point(6, 34), 0.4, Scalar(0, 0, 0));
    return panel;
}

// ---- calibration with the lens model of --model, and the rounds of the model methods
enum LensModel { LENS_STANDARD = 0, LENS_RATIONAL, LENS_FISHEYE };
//! at most this many rounds (refine, self-check, calibrate), each after the first with the lens
//! of the previous one; a round that does not lower the RMS by kMinRmsGain (relative) ends them
const int kMaxRounds = 5;
const double kMinRmsGain = 0.001;

struct Calibration
{
    double rms = -1;          // RMS reprojection error over all corners (px); -1: failed
    Mat K, D, stdIn, perView; // stdIn NaN where the model gives none (fisheye)
    std::vector<Mat> rv, tv;
};

//! per-view lists of any length; cv::calibrateCamera (standard, rational) or cv::fisheye::calibrate
Calibration calibrate(const std::vector<std::vector<Point3f> >& obj, const std::vector<std::vector<Point2f> >& pts,
                      Size size, int lens)
{
    Calibration c;
    try
    {
        if (lens != LENS_FISHEYE)
        {
            Mat stdEx;
            c.rms = calibrateCamera(obj, pts, size, c.K, c.D, c.rv, c.tv, c.stdIn, stdEx, c.perView,
                                    lens == LENS_RATIONAL ? CALIB_RATIONAL_MODEL : 0);
            return c;
        }
        fisheye::calibrate(obj, pts, size, c.K, c.D, c.rv, c.tv, fisheye::CALIB_RECOMPUTE_EXTRINSIC | fisheye::CALIB_FIX_SKEW,
                           TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-12));
        // RMS and per-view RMS as cv::calibrateCamera reports them
        c.perView = Mat((int)pts.size(), 1, CV_64F);
        double sum = 0; size_t n = 0;
        for (size_t v = 0; v < pts.size(); v++)
        {
            std::vector<Point2f> proj;
            fisheye::projectPoints(obj[v], proj, c.rv[v], c.tv[v], c.K, c.D);
            double e = 0;
            for (size_t i = 0; i < proj.size(); i++) { const Point2f d = proj[i] - pts[v][i]; e += d.dot(d); }
            c.perView.at<double>((int)v) = std::sqrt(e / std::max<size_t>(1, proj.size()));
            sum += e; n += proj.size();
        }
        c.rms = std::sqrt(sum / std::max<size_t>(1, n));
        c.stdIn = Mat(8, 1, CV_64F, Scalar(std::numeric_limits<double>::quiet_NaN()));
    }
    catch (const cv::Exception& e)
    {
        std::cerr << "warning: calibration failed: " << e.what() << "\n";
        c.rms = -1;
    }
    return c;
}

//! the corners of view v projected with the calibration
void projectView(const Calibration& c, int v, const std::vector<Point3f>& obj, int lens, std::vector<Point2f>& proj)
{
    if (lens == LENS_FISHEYE) fisheye::projectPoints(obj, proj, c.rv[v], c.tv[v], c.K, c.D);
    else projectPoints(obj, c.rv[v], c.tv[v], c.K, c.D, proj);
}

//! "value±std" (the value alone where the calibration gives no std)
std::string withStd(double value, double sd, int digits)
{
    return std::isfinite(sd) ? format("%.*f±%.*f", digits, value, digits, sd) : format("%.*f", digits, value);
}

//! per-corner quality overlay: boxplot weight 1 green, 0 red, failed grey, with the fit RMSE
void writeOverlay(const Mat& img, const std::vector<Point2f>& pts, const Mat& res, const Mat& w, const std::string& path)
{
    Mat overlay;
    cvtColor(img, overlay, COLOR_GRAY2BGR);
    for (int i = 0; i < res.rows; i++)
    {
        const bool failed = res.at<double>(i, CORNER_COL_STATUS) >= CORNER_FAILED;
        const Scalar col = failed ? Scalar(128, 128, 128) : w.at<double>(i) > 0 ? Scalar(0, 200, 0) : Scalar(0, 0, 255);
        circle(overlay, pts[i], 6, col, 2, LINE_AA);
        subpix_samples::drawLabel(overlay, format("%.1f", res.at<double>(i, CORNER_COL_RMSE)), Point(pts[i] + Point2f(7, -7)), 0.35, col);
    }
    imwrite(path, overlay);
}

} // namespace

//! the command line
struct Options
{
    Size board = Size(9, 6);
    double square = 1.0;
    int win = 0;
    std::string out = "subpix_calibration.yml";
    std::vector<std::string> inputs;
    bool charuco = false;
    double renderDepth = 0;  // --rendered: the rendered board's distance (m), 0 for none
    bool cells = true;       // --whole-windows: CornerModelParams::neighbourCells = false
    int views = 12;
    int supersample = 4;     // --supersample: the rendered views' points per pixel (per axis)
    int lensModel = LENS_STANDARD;
    std::string mrcalCorners;  // --mrcal-corners: the corners cache to write, empty for none
};

//! -1: parsed; else the exit code (help printed: 0, bad argument: 2)
int parseArgs(int argc, char** argv, Options& o)
{
    for (int i = 1; i < argc; i++)
    {
        const std::string a = argv[i];
        if (a == "--board" && i + 1 < argc) { if (std::sscanf(argv[++i], "%dx%d", &o.board.width, &o.board.height) != 2) { std::cerr << "bad --board\n"; return 2; } }
        else if (a == "--square" && i + 1 < argc) o.square = std::atof(argv[++i]);
        else if (a == "--win" && i + 1 < argc) o.win = std::atoi(argv[++i]);
        else if (a == "--out" && i + 1 < argc) o.out = argv[++i];
        else if (a == "--charuco") o.charuco = true;
        else if (a == "--whole-windows") o.cells = false;
        else if (a == "--mrcal-corners" && i + 1 < argc) o.mrcalCorners = argv[++i];
        else if (a == "--rendered" && i + 1 < argc)
        {
            o.renderDepth = std::atof(argv[++i]);
            if (!(o.renderDepth >= 0.2 && o.renderDepth <= 2.0)) { std::cerr << "bad --rendered (0.2 to 2 m)\n"; return 2; }
        }
        else if (a == "--model" && i + 1 < argc)
        {
            const std::string mdl = argv[++i];
            if (mdl == "standard") o.lensModel = LENS_STANDARD;
            else if (mdl == "rational") o.lensModel = LENS_RATIONAL;
            else if (mdl == "fisheye") o.lensModel = LENS_FISHEYE;
            else { std::cerr << "bad --model (standard, rational or fisheye)\n"; return 2; }
        }
        else if (a == "--views" && i + 1 < argc) o.views = std::max(3, std::atoi(argv[++i]));
        else if (a == "--supersample" && i + 1 < argc)
        {
            o.supersample = std::atoi(argv[++i]);
            if (!(o.supersample >= 1 && o.supersample <= 32)) { std::cerr << "bad --supersample (1 to 32)\n"; return 2; }
        }
        else if (a == "-h" || a == "--help")
        {
            std::cout << "usage: subpix_calibrate [--board WxH] [--square S] [--win N] [--model standard|rational|fisheye] [--whole-windows] [--mrcal-corners FILE] [--out FILE] images...|folder\n"
                         "       (--whole-windows: the model fits each window whole, CornerModelParams::neighbourCells = false;\n"
                         "       --mrcal-corners: mrcal's corners cache (filename x y weight) of the EXACT corners, and of cv::cornerSubPix's\n"
                         "       in FILE with .cornersubpix before its extension)\n"
                         "       subpix_calibrate --charuco [--views N] [--win N] [--out FILE]   (rendered ChArUco views)\n"
                         "       subpix_calibrate --rendered D [--views N] [--supersample S] [--win N] [--out FILE]   (rendered 9x6 chessboard views, D m away;\n"
                         "       S x S points per pixel, 4 by default: 16 renders the edges exactly, 4 places them within 1/8 px)\n";
            return 0;
        }
        else o.inputs.push_back(a);
    }
    if (o.charuco && !o.mrcalCorners.empty()) { std::cerr << "--mrcal-corners writes whole chessboards: not with --charuco\n"; return 2; }
    return -1;
}

//! the images to calibrate from: the arguments (files or folders), rendered ChArUco views, or the
//! default data (OpenCV's left*.jpg, else rendered views); -1 or an exit code
int inputFiles(Options& o, const std::string& outDir, std::vector<std::string>& files)
{
    for (const std::string& in : o.inputs)
    {
        if (utils::fs::isDirectory(in))
        {
            // the images in it (utils::fs::glob takes one pattern: every file, filtered by its extension)
            std::vector<std::string> f;
            utils::fs::glob(in, "*", f);
            std::sort(f.begin(), f.end());
            for (const std::string& name : f)
            {
                std::string ext = name.substr(name.rfind('.') == std::string::npos ? name.size() : name.rfind('.'));
                for (char& ch : ext) ch = (char)std::tolower((unsigned char)ch);
                if (ext == ".jpg" || ext == ".jpeg" || ext == ".png" || ext == ".bmp" || ext == ".tif" || ext == ".tiff")
                    files.push_back(name);
            }
        }
        else files.push_back(in);
    }
    if (o.charuco)
    {
#ifdef SUBPIX_HAVE_ARUCO
        if (!o.inputs.empty()) { std::cerr << "--charuco renders its own views: no image arguments\n"; return 2; }
        std::cout << "ChArUco: " << o.views << " views rendered into " << outDir << "/charuco\n";
        files = renderCharucoViews(outDir + "/charuco", o.views);
#else
        std::cerr << "error: --charuco needs OpenCV's aruco module (not found when this sample was built)\n";
        return 2;
#endif
    }
    else if (o.renderDepth > 0)
    {
        if (!o.inputs.empty()) { std::cerr << "--rendered renders its own views: no image arguments\n"; return 2; }
        const std::string dir = outDir + "/rendered";
        std::cout << "rendered: " << o.views << " views of a 9x6 board " << o.renderDepth << " m away (" << o.supersample << "x"
                  << o.supersample << " points per pixel), in " << dir << "\n";
        o.board = Size(9, 6);
        files = renderViews(dir, o.board, o.views, o.renderDepth, o.supersample);
    }
    else if (o.inputs.empty())
    {
        files = defaultImages();
        if (files.empty())
        {
            const std::string dir = outDir + "/rendered";
            std::cout << "OpenCV's samples/data/left*.jpg not found (looked in $SUBPIX_DATA and the OpenCV source that "
                         "scripts/fetch_opencv.sh puts in /var/cache/subpix); using 12 views rendered into " << dir << "\n";
            o.board = Size(9, 6);
            files = renderViews(dir, o.board, 12);
        }
        else
            std::cout << "default data: " << files.size() << " images from " << files[0].substr(0, files[0].rfind('/')) << "\n";
    }
    return -1;
}

//! the views with a detected board: every refinement starts from the same detected corners
struct Views
{
    std::vector<Mat> images;
    std::vector<std::vector<Point2f> > detected;
    std::vector<std::vector<Point3f> > objects;  // the board points of each view's corners
    std::vector<std::string> used;
    std::vector<Point3f> obj;                    // all the board's points
    Size imageSize;
    int failures = 0;
};

Views detectViews(const std::vector<std::string>& files, const Options& o)
{
    Views vs;
    for (int j = 0; j < o.board.height; j++)
        for (int i = 0; i < o.board.width; i++) vs.obj.push_back(Point3f((float)(i * o.square), (float)(j * o.square), 0));
    for (const std::string& f : files)
    {
        Mat img = imread(f, IMREAD_GRAYSCALE);
        if (img.empty()) { std::cerr << "warning: cannot read " << f << "\n"; vs.failures++; continue; }
        if (vs.imageSize.area() && img.size() != vs.imageSize) { std::cerr << "warning: " << f << " has a different size, skipped\n"; vs.failures++; continue; }
        std::vector<Point2f> c;
        std::vector<Point3f> ob = vs.obj;
#ifdef SUBPIX_HAVE_ARUCO
        if (o.charuco && !detectCharuco(img, c, ob)) { std::cerr << "warning: no ChArUco corners in " << f << "\n"; vs.failures++; continue; }
#endif
        if (!o.charuco && !findChessboardCorners(img, o.board, c, CALIB_CB_ADAPTIVE_THRESH + CALIB_CB_NORMALIZE_IMAGE))
        { std::cerr << "warning: no " << o.board.width << "x" << o.board.height << " board found in " << f << "\n"; vs.failures++; continue; }
        vs.imageSize = img.size();
        vs.images.push_back(img); vs.detected.push_back(c); vs.objects.push_back(ob); vs.used.push_back(f);
    }
    return vs;
}

//! the window: half the smallest distance between neighbouring corners minus one pixel, at most 15
//! (ChArUco: within the margin between a corner and the markers, an eighth of a square)
int chooseWindow(const Views& vs, const Options& o)
{
    if (o.win > 0) return o.win;
    if (!o.charuco) return subpix_samples::windowFromSpacing(vs.detected, o.board);
    double dmin = 1e9;
    for (const std::vector<Point2f>& c : vs.detected)
        for (size_t i = 0; i < c.size(); i++)
            for (size_t k = i + 1; k < c.size(); k++) dmin = std::min(dmin, (double)norm(c[i] - c[k]));
    return std::max(2, std::min(15, (int)std::floor(dmin / kCharucoMarginDiv)));
}

//! one method's corners and calibration
struct MethodRun
{
    std::vector<std::vector<Point2f> > pts;
    std::vector<std::vector<Point3f> > objs;
    std::vector<std::vector<Vec3d> > covs;  // the model methods: each corner's covariance (xx, xy, yy; px^2)
    std::vector<int> keptIdx;  // the views the method has corners in (findChessboardCornersSB may miss some)
    //! every view's corners in board order, those the self-check rejected too, and each corner's
    //! sigma (px, the root of the covariance's mean eigenvalue; 0: no covariance, -1: rejected);
    //! an empty view: no corners (for --mrcal-corners)
    std::vector<std::vector<Point2f> > allPts;
    std::vector<std::vector<double> > allSigma;
    int removed = 0, rounds = 1;
    double ms = 0;  // refinement (and self-check) time of the first round, without the overlay figure
    Calibration cal;
};

const TermCriteria kCrit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);

//! a method without rounds: no refinement, cv::cornerSubPix or findChessboardCornersSB, then the calibration
MethodRun runFixed(const Method& m, const Views& vs, const Options& o, int win, bool progress)
{
    MethodRun r;
    for (size_t v = 0; v < vs.detected.size(); v++)
    {
        if (progress) std::fprintf(stderr, "\r%-34s view %zu/%zu", m.name, v + 1, vs.detected.size());
        std::vector<Point2f> c = vs.detected[v];
        const auto t0 = std::chrono::steady_clock::now();
        bool ok = true;
        if (m.kind == 1) cornerSubPix(vs.images[v], c, Size(win, win), Size(-1, -1), kCrit);
        // (CALIB_CB_ACCURACY alone: with CALIB_CB_NORMALIZE_IMAGE, whose histogram equalisation
        // reshapes the edges, its corners on exact renders are 0.15 px off, 0.01-0.06 px without)
        else if (m.kind == 5) ok = findChessboardCornersSB(vs.images[v], o.board, c, CALIB_CB_ACCURACY);
        r.ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (ok) { r.pts.push_back(c); r.objs.push_back(m.kind == 5 ? vs.obj : vs.objects[v]); r.keptIdx.push_back((int)v); }
        r.allPts.push_back(ok ? c : std::vector<Point2f>());
        r.allSigma.push_back(std::vector<double>(ok ? c.size() : 0, 0.0));
    }
    if (r.pts.size() >= 3) r.cal = calibrate(r.objs, r.pts, vs.imageSize, o.lensModel);
    return r;
}

/** a model method in rounds: refine (round 1 without a lens, then with the lens of the previous
round's calibration), leave out the corners the self-check rejects (paper Eq. 12: outside the
boxplot fences of the fit RMSE, or failed), calibrate; until the RMS stops falling. The rounds'
rows are added to roundRows. */
MethodRun runRounds(const Method& m, const Views& vs, const Options& o, int win, bool progress, const std::string& outDir,
                    std::vector<std::string>& roundRows)
{
    MethodRun r;
    for (size_t v = 0; v < vs.detected.size(); v++) r.keptIdx.push_back((int)v);
    for (int round = 1; round <= kMaxRounds; round++)
    {
        CornerModelParams prm;
        prm.model = m.kind == 3 ? CORNER_MODEL_TANH : CORNER_MODEL_EXACT;
        prm.curvedEdges = m.kind == 4;
        prm.neighbourCells = o.cells;
        prm.correlatedNoise = true;  // (the residual budget's corner noise: JPEG photos correlate it)
        if (round > 1) { prm.cameraMatrix = r.cal.K; prm.distCoeffs = r.cal.D; prm.fisheye = o.lensModel == LENS_FISHEYE; }
        std::vector<std::vector<Point2f> > rp;
        std::vector<std::vector<Point3f> > ro;
        std::vector<std::vector<Vec3d> > rc;
        std::vector<std::vector<Point2f> > ap;
        std::vector<std::vector<double> > as;
        int rem = 0;
        double roundMs = 0;
        for (size_t v = 0; v < vs.detected.size(); v++)
        {
            if (progress) std::fprintf(stderr, "\r%-34s round %d view %zu/%zu", m.name, round, v + 1, vs.detected.size());
            std::vector<Point2f> c = vs.detected[v];
            const auto t0 = std::chrono::steady_clock::now();
            Mat res, w;
            cornerSubPixModelEx(vs.images[v], c, Size(win, win), Size(-1, -1), kCrit, res, prm);
            cornerWeights(res, w);
            roundMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            if (round == 1 && m.kind == 2 && v == 0) writeOverlay(vs.images[0], c, res, w, outDir + "/overlay.png");
            std::vector<Point2f> kc;
            std::vector<Point3f> ko;
            std::vector<Vec3d> kv;
            std::vector<double> sig(c.size(), -1.0);
            for (int i = 0; i < w.rows; i++)
                if (w.at<double>(i) > 0)
                {
                    kc.push_back(c[i]); ko.push_back(vs.objects[v][i]);
                    kv.push_back(Vec3d(res.at<double>(i, CORNER_COL_COV_XX), res.at<double>(i, CORNER_COL_COV_XY), res.at<double>(i, CORNER_COL_COV_YY)));
                    sig[i] = std::sqrt(std::max(0.0, 0.5 * (kv.back()[0] + kv.back()[2])));
                }
            rem += (int)(c.size() - kc.size());
            rp.push_back(kc); ro.push_back(ko); rc.push_back(kv); ap.push_back(c); as.push_back(sig);
        }
        if (round == 1) r.ms = roundMs;
        const Calibration next = calibrate(ro, rp, vs.imageSize, o.lensModel);
        roundRows.push_back(format("| %d | %s | %s | %.4f | %d | %.1f |", round, m.name, round == 1 ? "none" : "previous round's",
                                   next.rms, rem, roundMs));
        if (round > 1 && !(next.rms < r.cal.rms * (1 - kMinRmsGain))) break;  // no better: keep the previous round
        r.cal = next; r.pts.swap(rp); r.objs.swap(ro); r.covs.swap(rc); r.allPts.swap(ap); r.allSigma.swap(as);
        r.removed = rem; r.rounds = round;
        if (r.cal.rms < 0) break;
    }
    return r;
}

/** mrcal's corners cache (a vnlog "# filename x y weight", read by mrcal-calibrate-cameras
--corners-cache FILE --corners-cache-has-weights): each view's corners in board order, the self-check's
rejects as "-" (mrcal leaves them out), a view without corners as one row "filename - - -". mrcal
divides a point's residual by its weight's inverse: the weight is the median corner's sigma over the
corner's own (1 where there is no covariance), so the weights say how the corners' noise differs and
mrcal's own noise level stays in pixels of a typical corner. Both use pixel centres at integer
coordinates. Returns the median sigma (0: no covariances), -1 if the file cannot be written. */
double writeMrcalCorners(const std::string& path, const MethodRun& r, const Views& vs)
{
    std::vector<double> s;
    for (const std::vector<double>& view : r.allSigma)
        for (double x : view) if (x > 0) s.push_back(x);
    double nominal = 0;
    if (!s.empty()) { std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end()); nominal = s[s.size() / 2]; }
    FILE* f = std::fopen(path.c_str(), "w");
    if (!f) return -1;
    std::fprintf(f, "# filename x y weight\n");
    for (size_t v = 0; v < vs.used.size(); v++)
    {
        const char* name = vs.used[v].c_str();
        if (v >= r.allPts.size() || r.allPts[v].empty()) { std::fprintf(f, "%s - - -\n", name); continue; }
        for (size_t i = 0; i < r.allPts[v].size(); i++)
        {
            const double sig = r.allSigma[v][i];
            if (sig < 0) std::fprintf(f, "%s %.6f %.6f -\n", name, r.allPts[v][i].x, r.allPts[v][i].y);
            else std::fprintf(f, "%s %.6f %.6f %.6f\n", name, r.allPts[v][i].x, r.allPts[v][i].y, sig > 0 ? nominal / sig : 1.0);
        }
    }
    return std::fclose(f) == 0 ? nominal : -1;
}

//! FILE with ".cornersubpix" before its extension (or at its end)
std::string cornerSubPixCachePath(const std::string& path)
{
    const size_t slash = path.rfind('/'), dot = path.rfind('.');
    const size_t at = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? path.size() : dot;
    return path.substr(0, at) + ".cornersubpix" + path.substr(at);
}

/** Where a calibration's residual comes from: each corner's reprojection residual r against the
noise its fit predicts (its 2x2 covariance C). Were corner noise all there is, the residual's sum of
squares would be (1 - p / 2N) sum tr C (N corners, p calibrated parameters: the residual's
degrees of freedom) and sum r^T C^-1 r would be 2N - p; the ratio of the RMS residual to that
prediction says how much of the residual the corners explain, per view and per region of the
image (kCols x kRows). */
struct ResidualBudget
{
    static const int kCols = 4, kRows = 3;
    double obs = 0, pred = 0, chi2 = 0;  // sums of |r|^2, of tr C (px^2), of r^T C^-1 r
    int n = 0, params = 0;
    std::vector<double> viewObs, viewPred;
    double cellObs[kRows][kCols] = {}, cellPred[kRows][kCols] = {};
    Size imageSize;
    std::vector<Point2f> at;  // the corners and their residuals, for the figure
    std::vector<Point2d> res;

    //! lens: the parameters cv::calibrateCamera (standard 9, rational 12) or cv::fisheye::calibrate
    //! (8, skew fixed) fits, and 6 per view
    ResidualBudget(const MethodRun& r, const Calibration& cal, Size size, int lens) : imageSize(size)
    {
        params = (lens == LENS_FISHEYE ? 8 : lens == LENS_RATIONAL ? 12 : 9) + 6 * (int)r.pts.size();
        for (size_t v = 0; v < r.pts.size(); v++)
        {
            std::vector<Point2f> proj;
            projectView(cal, (int)v, r.objs[v], lens, proj);
            double vo = 0, vp = 0;
            for (size_t i = 0; i < proj.size(); i++)
            {
                const Point2d e(r.pts[v][i] - proj[i]);
                const Vec3d& c = r.covs[v][i];
                const double det = c[0] * c[2] - c[1] * c[1];
                if (!(det > 0)) continue;  // (a corner without a covariance: none here, the self-check kept fits only)
                const double e2 = e.dot(e), tr = c[0] + c[2];
                chi2 += (c[2] * e.x * e.x - 2 * c[1] * e.x * e.y + c[0] * e.y * e.y) / det;
                obs += e2; pred += tr; vo += e2; vp += tr; n++;
                const int cx = std::min(kCols - 1, std::max(0, (int)(r.pts[v][i].x * kCols / size.width)));
                const int cy = std::min(kRows - 1, std::max(0, (int)(r.pts[v][i].y * kRows / size.height)));
                cellObs[cy][cx] += e2; cellPred[cy][cx] += tr;
                at.push_back(r.pts[v][i]); res.push_back(e);
            }
            viewObs.push_back(vo); viewPred.push_back(vp);
        }
    }
    double dofShare() const { return std::max(0.0, 1.0 - (double)params / (2.0 * n)); }
    //! RMS residual / the RMS residual corner noise alone would leave (-1: no corners)
    double ratio(double o, double p) const { return p > 0 && dofShare() > 0 ? std::sqrt(o / (p * dofShare())) : -1; }
    double ratio() const { return ratio(obs, pred); }
    double viewRatio(size_t v) const { return ratio(viewObs[v], viewPred[v]); }
    //! the share of the residual's variance the corners' noise explains
    double explained() const { return obs > 0 ? pred * dofShare() / obs : 0; }

    void print(const char* method, const char* lensName) const
    {
        if (n == 0 || !(dofShare() > 0)) { std::printf("\n(%s: too few corners for the residual's budget)\n", method); return; }
        std::printf("\nResidual against the corners' own noise (%s, %s lens model: %d corners, %d parameters)\n\n", method, lensName, n, params);
        std::printf("| RMS residual px | corner noise px | residual ÷ corner noise | whitened residual per degree of freedom |\n|---|---|---|---|\n");
        std::printf("| %.4f | %.4f | %.2f | %.2f |\n", std::sqrt(obs / n), std::sqrt(pred * dofShare() / n), ratio(), chi2 / (2.0 * n - params));
        std::printf("\nResidual ÷ corner noise per region of the image (%d × %d; –: no corner there)\n\n| region |", kCols, kRows);
        for (int c = 0; c < kCols; c++) std::printf(" x %d/%d |", c + 1, kCols);
        std::printf("\n|---|");
        for (int c = 0; c < kCols; c++) std::printf("---|");
        std::printf("\n");
        for (int y = 0; y < kRows; y++)
        {
            std::printf("| y %d/%d |", y + 1, kRows);
            for (int x = 0; x < kCols; x++)
                if (cellPred[y][x] > 0) std::printf(" %.2f |", ratio(cellObs[y][x], cellPred[y][x])); else std::printf(" – |");
            std::printf("\n");
        }
        // nearly all: at least 80 %, the residual then within 12 % of the corners' noise (1 / sqrt(0.8))
        const double e = explained();
        if (e >= 0.8)
            std::printf("\nCorner noise explains %.0f %% of the residual variance: the corners are what limits this calibration.\n", 100 * std::min(e, 1.0));
        else
            std::printf("\nCorner noise explains %.1f %% of the residual variance; the rest%s is the lens model, the board or the capture.\n",
                        100 * e, e >= 0.5 ? " (a smaller part)" : "");
    }

    //! the residual vectors at their corners over all views, with the regions and their ratios
    void drawFigure(const std::string& path) const
    {
        const double s = std::min(1.0, 960.0 / imageSize.width);
        Mat fig(cvRound(imageSize.height * s), cvRound(imageSize.width * s), CV_8UC3, Scalar(255, 255, 255));
        const double rms = std::sqrt(obs / std::max(1, n));
        const double arrow = rms > 0 ? 0.02 * fig.cols / rms : 0;  // an RMS residual is 2 % of the figure's width
        for (int y = 1; y < kRows; y++) line(fig, Point(0, y * fig.rows / kRows), Point(fig.cols, y * fig.rows / kRows), Scalar(210, 210, 210));
        for (int x = 1; x < kCols; x++) line(fig, Point(x * fig.cols / kCols, 0), Point(x * fig.cols / kCols, fig.rows), Scalar(210, 210, 210));
        for (size_t i = 0; i < at.size(); i++)
        {
            const Point2d p(at[i].x * s, at[i].y * s);
            arrowedLine(fig, p, p + res[i] * arrow, Scalar(0, 0, 200), 1, LINE_AA, 0, 0.2);
        }
        for (int y = 0; y < kRows; y++)
            for (int x = 0; x < kCols; x++)
                if (cellPred[y][x] > 0)
                    subpix_samples::drawLabel(fig, format("%.2fx noise", ratio(cellObs[y][x], cellPred[y][x])),
                                              Point(x * fig.cols / kCols + 6, y * fig.rows / kRows + 16), 0.45, Scalar(0, 120, 0));
        subpix_samples::drawLabel(fig, format("residual vectors x%.0f (RMS %.3f px); per region: RMS residual / corner noise", arrow / s, rms),
                                  Point(6, fig.rows - 8), 0.45, Scalar(0, 0, 0));
        imwrite(path, fig);
    }
};

//! the per-view RMS reprojection error table, one column per method (and, given, the EXACT
//! method's residual against its corners' noise)
void printPerView(const std::vector<Method>& methods, const std::vector<std::vector<double> >& perViewRms,
                  const std::vector<std::string>& used, const std::vector<double>& noiseRatio)
{
    std::printf("\nPer-view RMS reprojection error (px)\n\n| view |");
    for (const Method& m : methods) std::printf(" %s |", m.name);
    if (!noiseRatio.empty()) std::printf(" EXACT: residual ÷ corner noise |");
    std::printf("\n|---|");
    for (size_t k = 0; k < perViewRms.size() + !noiseRatio.empty(); k++) std::printf("---|");
    std::printf("\n");
    for (size_t v = 0; v < used.size(); v++)
    {
        std::printf("| %s |", used[v].substr(used[v].rfind('/') + 1).c_str());
        for (size_t k = 0; k < perViewRms.size(); k++)
            if (perViewRms[k][v] >= 0) std::printf(" %.3f |", perViewRms[k][v]); else std::printf(" – |");
        if (!noiseRatio.empty())
        {
            if (noiseRatio[v] >= 0) std::printf(" %.2f |", noiseRatio[v]); else std::printf(" – |");
        }
        std::printf("\n");
    }
}

int main(int argc, char** argv)
{
    Options o;
    const int parsed = parseArgs(argc, argv, o);
    if (parsed >= 0) return parsed;
    const std::string outDir = o.out.find('/') == std::string::npos ? std::string(".") : o.out.substr(0, o.out.rfind('/'));
    std::vector<std::string> files;
    const int listed = inputFiles(o, outDir, files);
    if (listed >= 0) return listed;
    const Views vs = detectViews(files, o);
    if (vs.images.size() < 3)
    {
        std::cerr << "error: " << vs.images.size() << " usable views, at least 3 are needed\n";
        return 1;
    }
    const int win = chooseWindow(vs, o);
    if (o.charuco) std::cout << vs.used.size() << " views, ChArUco board 8x6 squares";
    else std::cout << vs.used.size() << " views, board " << o.board.width << "x" << o.board.height;
    std::cout << ", window " << 2 * win + 1 << "x" << 2 * win + 1 << " (winSize " << win << ")\n\n";

    std::vector<Method> methods = {{"none", 0}, {"cv::cornerSubPix", 1}, {"cornerSubPixModel EXACT", 2}, {"cornerSubPixModel TANH", 3},
                                   {"cornerSubPixModel EXACT curved", 4}, {"findChessboardCornersSB ACCURACY", 5}};
    if (o.charuco) methods.pop_back();  // a chessboard detector
    utils::fs::createDirectories(outDir);
    std::vector<Mat> panels;
    std::vector<std::vector<double> > perViewRms;  // [method][view], -1 where the method has no corners
#if defined(__unix__) || defined(__APPLE__)
    const bool progress = isatty(2);  // a progress line on a terminal only
#else
    const bool progress = false;
#endif
    std::printf("| method | RMS reproj. px | fx | fy | cx | cy | k1 | k2 | removed by self-check | rounds | refine ms |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    Mat bestK, bestD; double bestRms = 1e9; std::string bestName;
    std::vector<std::string> roundRows;  // the rounds of the model methods, printed after the table
    std::vector<ResidualBudget> budgets;   // the EXACT method's (one or none)
    std::vector<std::string> mrcalNotes;   // --mrcal-corners: the files written
    for (const Method& m : methods)
    {
        const bool model = m.kind >= 2 && m.kind <= 4;
        const MethodRun r = model ? runRounds(m, vs, o, win, progress, outDir, roundRows) : runFixed(m, vs, o, win, progress);
        const Calibration& cal = r.cal;
        if (progress) std::fprintf(stderr, "\r%-60s\r", "");
        if (!o.mrcalCorners.empty() && (m.kind == 1 || m.kind == 2))
        {
            const std::string path = m.kind == 2 ? o.mrcalCorners : cornerSubPixCachePath(o.mrcalCorners);
            const double nominal = writeMrcalCorners(path, r, vs);
            if (nominal < 0) { std::cerr << "error: cannot write " << path << "\n"; return 1; }
            mrcalNotes.push_back(nominal > 0 ? format("wrote %s (mrcal's corners cache of %s: weight %.4f px / the corner's sigma, "
                                                      "the self-check's rejects as -)", path.c_str(), m.name, nominal)
                                             : format("wrote %s (mrcal's corners cache of %s, weight 1)", path.c_str(), m.name));
        }
        perViewRms.push_back(std::vector<double>(vs.detected.size(), -1.0));
        if (r.pts.size() < 3) { std::printf("| %s | (board found in %zu views only) |\n", m.name, r.pts.size()); continue; }
        if (cal.rms < 0) { std::printf("| %s | (calibration failed) |\n", m.name); continue; }
        std::vector<Point2d> resid;
        for (size_t v = 0; v < r.pts.size(); v++)
        {
            std::vector<Point2f> proj;
            projectView(cal, (int)v, r.objs[v], o.lensModel, proj);
            for (size_t i = 0; i < proj.size(); i++) resid.push_back(Point2d(r.pts[v][i] - proj[i]));
        }
        panels.push_back(residualPanel(m.name, resid));
        for (size_t k = 0; k < r.keptIdx.size(); k++) perViewRms.back()[r.keptIdx[k]] = cal.perView.at<double>((int)k);
        const Mat& K = cal.K; const Mat& D = cal.D; const Mat& sd = cal.stdIn;
        std::printf("| %s | %.4f | %s | %s | %s | %s | %s | %s | %s | %d | %.1f |\n", m.name, cal.rms,
                    withStd(K.at<double>(0, 0), sd.at<double>(0), 2).c_str(), withStd(K.at<double>(1, 1), sd.at<double>(1), 2).c_str(),
                    withStd(K.at<double>(0, 2), sd.at<double>(2), 2).c_str(), withStd(K.at<double>(1, 2), sd.at<double>(3), 2).c_str(),
                    withStd(D.at<double>(0), sd.at<double>(4), 4).c_str(), withStd(D.at<double>(1), sd.at<double>(5), 4).c_str(),
                    model ? std::to_string(r.removed).c_str() : "–", r.rounds, r.ms);
        if (m.kind >= 1 && cal.rms < bestRms) { bestRms = cal.rms; bestK = K; bestD = D; bestName = m.name; }
        if (m.kind == 2) budgets.push_back(ResidualBudget(r, cal, vs.imageSize, o.lensModel));
    }
    // the rounds of the model methods
    std::printf("\nRounds (refine, leave out the corners the self-check rejects, calibrate; then again with the "
                "calibrated lens, until the RMS stops falling by %.1f %%)\n\n| round | method | lens | RMS reproj. px | "
                "removed by self-check | refine ms |\n|---|---|---|---|---|---|\n", 100 * kMinRmsGain);
    for (const std::string& row : roundRows) std::printf("%s\n", row.c_str());
    std::vector<double> viewRatio(vs.used.size(), -1.0);
    if (!budgets.empty())
        for (size_t v = 0; v < vs.used.size(); v++) viewRatio[v] = budgets[0].viewRatio(v);
    printPerView(methods, perViewRms, vs.used, budgets.empty() ? std::vector<double>() : viewRatio);
    const char* lensName = o.lensModel == LENS_FISHEYE ? "fisheye" : o.lensModel == LENS_RATIONAL ? "rational" : "standard";
    if (!budgets.empty())
    {
        budgets[0].print("cornerSubPixModel EXACT", lensName);
        budgets[0].drawFigure(outDir + "/residual_vectors.png");
    }
    Mat figure;
    hconcat(panels, figure);
    imwrite(outDir + "/residuals.png", figure);
    std::cout << "\nwrote " << outDir << "/residuals.png (per-corner reprojection residuals, one panel per method), "
              << outDir << "/residual_vectors.png (cornerSubPixModel EXACT's residual vectors in the image, per region against the corners' noise) and "
              << outDir << "/overlay.png (fit RMSE per corner on the first view: green kept, red rejected by the self-check)\n";
    FileStorage fs(o.out, FileStorage::WRITE);
    if (!fs.isOpened()) { std::cerr << "error: cannot write " << o.out << "\n"; return 1; }
    fs << "method" << bestName << "image_width" << vs.imageSize.width << "image_height" << vs.imageSize.height
       << "distortion_model" << lensName
       << "camera_matrix" << bestK << "distortion_coefficients" << bestD << "rms" << bestRms;
    std::cout << "wrote " << o.out << " (" << bestName << ", lowest RMS)\n";
    for (const std::string& note : mrcalNotes) std::cout << note << "\n";
    if (vs.failures)
    {
        // the views that worked were processed; the exit code still reports the bad inputs
        std::cout << vs.failures << " input(s) skipped, see warnings\n";
        return 3;
    }
    return 0;
}
