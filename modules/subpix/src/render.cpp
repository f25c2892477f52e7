// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// renderChessboard: exact synthetic chessboard images (supersampled, blurred, pixel-integrated).
#include "precomp.hpp"
#include "lens.hpp"

namespace cv {

namespace {

Matx33d rodriguesToMatrix(const Vec3d& r)
{
    const double th = norm(r);
    if (th < 1e-15) return Matx33d::eye();
    const Vec3d k = r * (1.0 / th);
    const Matx33d K(0, -k[2], k[1], k[2], 0, -k[0], -k[1], k[0], 0);
    return Matx33d::eye() + std::sin(th) * K + (1 - std::cos(th)) * (K * K);
}

Mat_<double> toDoubleVector(InputArray a, const char* what)
{
    Mat m = a.getMat();
    if (m.empty()) return Mat_<double>();
    if (!(m.total() == 0 || m.isContinuous()))
        CV_Error(Error::StsBadArg, std::string(what) + ": must be a continuous array");
    Mat_<double> d;
    m.reshape(1, 1).convertTo(d, CV_64F);
    return d;
}

//! The camera (cv::projectPoints' or cv::fisheye's lens, lens.hpp) and a board pose.
struct BoardCamera
{
    subpix::Lens lens;
    Matx33d H, Hi;  // board plane (X, Y, 1) -> camera ray, and its inverse

    BoardCamera(InputArray _K, InputArray _dist, InputArray _rvec, InputArray _tvec, bool fisheye, const char* fn)
        : lens(_K, _dist, fisheye, fn)
    {
        const Mat_<double> rv = toDoubleVector(_rvec, "rvec"), tv = toDoubleVector(_tvec, "tvec");
        CV_CheckEQ((int)rv.total(), 3, "rvec must have 3 elements");
        CV_CheckEQ((int)tv.total(), 3, "tvec must have 3 elements");
        CV_Check((int)rv.total(), checkRange(rv) && checkRange(tv), "rvec and tvec must be finite");
        const Matx33d R = rodriguesToMatrix(Vec3d(rv(0), rv(1), rv(2)));
        H = Matx33d(R(0, 0), R(0, 1), tv(0), R(1, 0), R(1, 1), tv(1), R(2, 0), R(2, 1), tv(2));
        CV_Check(determinant(H), std::abs(determinant(H)) > 1e-12, "the board plane passes through the camera centre");
        Hi = H.inv();
    }
};

} // namespace

void projectChessboardCorners(OutputArray _corners, InputArray K, InputArray dist, InputArray rvec,
                              InputArray tvec, Size boardSquares, double squareSize, bool fisheye)
{
    CV_CheckGE(boardSquares.width, 2, "projectChessboardCorners: the board needs at least 2x2 squares");
    CV_CheckGE(boardSquares.height, 2, "projectChessboardCorners: the board needs at least 2x2 squares");
    const BoardCamera cam(K, dist, rvec, tvec, fisheye, "projectChessboardCorners");
    Mat_<Vec2d> out((boardSquares.width - 1) * (boardSquares.height - 1), 1);
    int n = 0;
    for (int j = 1; j < boardSquares.height; j++)
        for (int i = 1; i < boardSquares.width; i++)
        {
            const Vec3d c = cam.H * Vec3d(i * squareSize, j * squareSize, 1.0);
            Point2d p;
            CV_Check(c[2], cam.lens.project(c, p), "projectChessboardCorners: a corner is outside the lens's field (behind the camera)");
            out(n++) = Vec2d(p.x, p.y);
        }
    out.copyTo(_corners);
}

namespace {

/** The planar target seen by the camera: each supersample mapped through the inverse lens
distortion and pose onto the plane Z = 0, where cell(i, j) (the cell [i s, (i+1) s) x [j s, (j+1) s),
0 <= i < cells.width, 0 <= j < cells.height) says whether it is dark; the rest of the plane is
bright. Then the Gaussian PSF and the integration over each pixel's area. */
//! the target's cells (their number and side) and the gray levels of the dark ones and the rest
struct TargetLook
{
    Size cells;
    double cellSize, gMin, gMax;
};

template<typename IsDark>
void renderTarget(OutputArray _image, Rect roi, const BoardCamera& cam, const TargetLook& look, double psfSigma,
                  int supersample, IsDark isDark)
{
    const Size cells = look.cells;
    const double cellSize = look.cellSize, gMin = look.gMin, gMax = look.gMax;
    const double boardW = cells.width * cellSize, boardH = cells.height * cellSize;
    // supersampled grid over the roi plus a margin for the PSF
    const int S = supersample;
    const int margin = psfSigma > 0 ? (int)std::ceil(4 * psfSigma) + 1 : 0;
    const Rect ext(roi.x - margin, roi.y - margin, roi.width + 2 * margin, roi.height + 2 * margin);
    Mat_<float> hi(ext.height * S, ext.width * S);
    parallel_for_(Range(0, hi.rows), [&](const Range& rows) {
        for (int r = rows.start; r < rows.end; r++)
        {
            float* out = hi[r];
            const double y = ext.y - 0.5 + (r + 0.5) / S;  // pixel centres at integer coordinates
            for (int c = 0; c < hi.cols; c++)
            {
                const double x = ext.x - 0.5 + (c + 0.5) / S;
                Vec3d ray;
                const bool seen = cam.lens.ray(Point2d(x, y), ray);  // no ray beyond a distortion's fold
                const Vec3d b = seen ? cam.Hi * ray : Vec3d(0, 0, -1);
                double value = gMax;
                if (b[2] > 0)
                {
                    const double X = b[0] / b[2], Y = b[1] / b[2];
                    if (X >= 0 && X < boardW && Y >= 0 && Y < boardH)
                    {
                        const long i = (long)std::floor(X / cellSize), j = (long)std::floor(Y / cellSize);
                        value = isDark(i, j) ? gMin : gMax;
                    }
                }
                out[c] = (float)value;
            }
        }
    });
    // Gaussian PSF, then integration over each pixel's area
    if (psfSigma > 0)
        GaussianBlur(hi, hi, Size(), psfSigma * S, psfSigma * S, BORDER_REFLECT);
    Mat lo;
    if (S > 1) resize(hi, lo, ext.size(), 0, 0, INTER_AREA);
    else lo = hi;
    lo(Rect(margin, margin, roi.width, roi.height)).copyTo(_image);
}

} // namespace

//! the arguments both renderers share (fn: the function's name, a string literal)
#define SUBPIX_CHECK_RENDER_ARGS(fn) \
    CV_Check(roi.width, roi.width > 0 && roi.height > 0, fn ": empty roi"); \
    CV_Check(cellSize, cellSize > 0 && std::isfinite(cellSize), fn ": the square or cell size must be positive"); \
    CV_Check(psfSigma, psfSigma >= 0 && psfSigma < 100, fn ": psfSigma must be in [0, 100)"); \
    CV_Check(supersample, supersample >= 1 && supersample <= 32, fn ": supersample must be 1..32"); \
    CV_Check(gMin, std::abs(gMin) < 1e30 && std::abs(gMax) < 1e30, fn ": gray levels must be finite and below 1e30 (float image)")

void renderChessboard(OutputArray _image, Rect roi, InputArray _K, InputArray _dist, InputArray _rvec,
                      InputArray _tvec, Size boardSquares, double squareSize, double gMin, double gMax,
                      double psfSigma, int supersample, bool fisheye)
{
    CV_INSTRUMENT_REGION();
    const double cellSize = squareSize;
    SUBPIX_CHECK_RENDER_ARGS("renderChessboard");
    CV_CheckGE(boardSquares.width, 1, "renderChessboard: the board needs at least one square");
    CV_CheckGE(boardSquares.height, 1, "renderChessboard: the board needs at least one square");
    const BoardCamera cam(_K, _dist, _rvec, _tvec, fisheye, "renderChessboard");
    renderTarget(_image, roi, cam, TargetLook{boardSquares, squareSize, gMin, gMax}, psfSigma, supersample,
                 [](long i, long j) { return (i + j) % 2 == 0; });
}

void renderPlanarTarget(OutputArray _image, Rect roi, InputArray _K, InputArray _dist, InputArray _rvec,
                        InputArray _tvec, InputArray _pattern, double cellSize, double gMin, double gMax,
                        double psfSigma, int supersample, bool fisheye)
{
    CV_INSTRUMENT_REGION();
    SUBPIX_CHECK_RENDER_ARGS("renderPlanarTarget");
    const Mat pattern = _pattern.getMat();
    CV_Check(pattern.type(), pattern.type() == CV_8UC1 && !pattern.empty(), "renderPlanarTarget: pattern must be a non-empty CV_8UC1 matrix");
    const BoardCamera cam(_K, _dist, _rvec, _tvec, fisheye, "renderPlanarTarget");
    renderTarget(_image, roi, cam, TargetLook{pattern.size(), cellSize, gMin, gMax}, psfSigma, supersample,
                 [&](long i, long j) { return pattern.at<uchar>((int)j, (int)i) < 128; });
}

} // namespace cv
