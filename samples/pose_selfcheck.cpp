// Board pose with the self-check of Yang et al. 2018: cornerSubPixModel -> cornerWeights ->
// solvePnPWeighted, against cornerSubPix -> solvePnP, on each image; draws the axes and marks the
// corners the self-check rejected.
//
//   pose_selfcheck [--board 9x6] [--square 0.025] [--calib intrinsics.yml] [--outdir DIR] image...
//
// Defaults: OpenCV's samples/data/left*.jpg and left_intrinsics.yml ($SUBPIX_DATA).
#include <opencv2/core.hpp>
#include <opencv2/core/utils/filesystem.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/subpix.hpp>
#include "samples_utility.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

using namespace cv;

int main(int argc, char** argv)
{
    Size board(9, 6);
    double square = 0.025;
    std::string calib, outdir = ".";
    std::vector<std::string> files;
    for (int i = 1; i < argc; i++)
    {
        const std::string a = argv[i];
        if (a == "--board" && i + 1 < argc) { if (std::sscanf(argv[++i], "%dx%d", &board.width, &board.height) != 2) { std::cerr << "bad --board\n"; return 2; } }
        else if (a == "--square" && i + 1 < argc) square = std::atof(argv[++i]);
        else if (a == "--calib" && i + 1 < argc) calib = argv[++i];
        else if (a == "--outdir" && i + 1 < argc) outdir = argv[++i];
        else if (a == "-h" || a == "--help") { std::cout << "usage: pose_selfcheck [--board WxH] [--square S] [--calib FILE] [--outdir DIR] images...\n"; return 0; }
        else files.push_back(a);
    }
    const char* data = std::getenv("SUBPIX_DATA");
    if (files.empty() && data)
        for (int i = 1; i <= 14; i++)
        {
            const std::string f = format("%s/left%02d.jpg", data, i);
            if (utils::fs::exists(f)) files.push_back(f);
        }
    if (calib.empty() && data) calib = std::string(data) + "/left_intrinsics.yml";
    if (files.empty() || calib.empty())
    {
        std::cerr << "error: give images and --calib, or set SUBPIX_DATA to OpenCV's samples/data\n";
        return 1;
    }
    FileStorage fs(calib, FileStorage::READ);
    Mat K, D;
    if (fs.isOpened()) { fs["camera_matrix"] >> K; fs["distortion_coefficients"] >> D; }
    if (K.empty()) { std::cerr << "error: no camera_matrix in " << calib << "\n"; return 1; }
    utils::fs::createDirectories(outdir);

    std::vector<Point3f> obj;
    for (int j = 0; j < board.height; j++)
        for (int i = 0; i < board.width; i++) obj.push_back(Point3f((float)(i * square), (float)(j * square), 0));
    const TermCriteria crit(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-4);
    std::printf("| image | rejected | A reproj. RMS px | B reproj. RMS px, all corners | B, kept corners | rotation A-B ° | translation A-B mm |\n|---|---|---|---|---|---|---|\n");
    int done = 0;
    for (const std::string& f : files)
    {
        Mat img = imread(f, IMREAD_GRAYSCALE);
        std::vector<Point2f> c;
        if (img.empty()) { std::cerr << "warning: cannot read " << f << "\n"; continue; }
        if (!findChessboardCorners(img, board, c)) { std::cerr << "warning: no board in " << f << "\n"; continue; }
        const int wh = subpix_samples::windowFromSpacing({c}, board);  // from this view's corner spacing
        const Size win(wh, wh);
        // A: cornerSubPix -> solvePnP
        std::vector<Point2f> ca = c, cb = c;
        cornerSubPix(img, ca, win, Size(-1, -1), crit);
        Mat ra, ta;
        solvePnP(obj, ca, K, D, ra, ta, false, SOLVEPNP_IPPE);
        solvePnPRefineLM(obj, ca, K, D, ra, ta);
        // B: cornerSubPixModel -> self-check weights -> weighted object-space PnP
        Mat res, w, rb, tb;
        cornerSubPixModelEx(img, cb, win, Size(-1, -1), crit, res);
        cornerWeights(res, w);
        if (!solvePnPWeighted(obj, cb, K, D, w, rb, tb)) { std::cerr << "warning: weighted pose failed on " << f << "\n"; continue; }
        auto rms = [&](const std::vector<Point2f>& pts, const Mat& r, const Mat& t, const Mat& weights) {
            std::vector<Point2f> proj;
            projectPoints(obj, r, t, K, D, proj);
            double s = 0; int n = 0;
            for (size_t i = 0; i < pts.size(); i++)
                if (weights.empty() || weights.at<double>((int)i) > 0) { s += std::pow(norm(pts[i] - proj[i]), 2); n++; }
            return std::sqrt(s / std::max(1, n));
        };
        Mat Ra, Rb, dr;
        Rodrigues(ra, Ra); Rodrigues(rb, Rb); Rodrigues(Mat(Ra.t() * Rb), dr);
        const int rejected = countNonZero(w == 0);
        std::printf("| %s | %d | %.3f | %.3f | %.3f | %.4f | %.3f |\n", f.substr(f.rfind('/') + 1).c_str(), rejected,
                    rms(ca, ra, ta, Mat()), rms(cb, rb, tb, Mat()), rms(cb, rb, tb, w), norm(dr) * 180 / CV_PI, 1000 * norm(ta - tb));
        Mat vis;
        cvtColor(img, vis, COLOR_GRAY2BGR);
        drawFrameAxes(vis, K, D, rb, tb, (float)(3 * square), 2);
        for (size_t i = 0; i < cb.size(); i++)
            circle(vis, cb[i], 5, w.at<double>((int)i) > 0 ? Scalar(0, 200, 0) : Scalar(0, 0, 255), w.at<double>((int)i) > 0 ? 1 : 2, LINE_AA);
        const std::string name = f.substr(f.rfind('/') + 1);
        imwrite(outdir + "/pose_" + name.substr(0, name.rfind('.')) + ".png", vis);
        done++;
    }
    std::cout << "\n" << done << " poses; wrote " << outdir << "/pose_*.png (axes of the weighted pose, rejected corners in red)\n";
    return done > 0 ? 0 : 1;
}
