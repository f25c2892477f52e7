// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// cornerSubPixModel: Levenberg–Marquardt fit of the blurred-corner model to each window.
#include "precomp.hpp"
#include "corner_fit.hpp"

namespace cv { namespace subpix {

namespace {

typedef Eigen::Matrix<double, NPARAMS, NPARAMS> Mat7;
typedef Eigen::Matrix<double, NPARAMS, 1> Vec7;

template<typename T> inline double grayAt(const uchar* row, int x, int cn)
{
    const T* p = reinterpret_cast<const T*>(row) + x * cn;
    if (cn == 1) return (double)p[0];
    // BGR(A) to gray with the weights of cv::COLOR_BGR2GRAY
    return 0.114 * p[0] + 0.587 * p[1] + 0.299 * p[2];
}

double grayPixel(const Mat& img, int x, int y)
{
    const uchar* row = img.ptr(y);
    const int cn = img.channels();
    switch (img.depth())
    {
    case CV_8U:  return grayAt<uchar>(row, x, cn);
    case CV_16U: return grayAt<ushort>(row, x, cn);
    case CV_32F: return grayAt<float>(row, x, cn);
    default:     return grayAt<double>(row, x, cn);
    }
}

//! Accumulated normal equations of one model evaluation over the window.
struct Normal
{
    Mat7 A;       // J^T J
    Vec7 g;       // J^T r, r = model - data
    double cost;  // sum r^2
};

} // namespace

bool WindowData::load(const Mat& img, Point2d corner, Size win, Size zeroZone)
{
    center = Point(cvRound(corner.x), cvRound(corner.y));
    halfW = win.width; halfH = win.height;
    stride = 2 * halfW + 3;
    // gray values of the window plus a one-pixel rim for the gradients; NaN outside the image
    buf.assign((size_t)stride * (2 * halfH + 3), std::numeric_limits<double>::quiet_NaN());
    u.clear(); v.clear(); val.clear(); coarse.clear();
    int expected = 0;
    for (int j = -halfH - 1; j <= halfH + 1; j++)
    {
        const int y = center.y + j;
        if (y < 0 || y >= img.rows) continue;
        for (int i = -halfW - 1; i <= halfW + 1; i++)
        {
            const int x = center.x + i;
            if (x < 0 || x >= img.cols) continue;
            buf[(size_t)(j + halfH + 1) * stride + (i + halfW + 1)] = grayPixel(img, x, y);
        }
    }
    for (int j = -halfH; j <= halfH; j++)
        for (int i = -halfW; i <= halfW; i++)
        {
            if (std::abs(i) <= zeroZone.width && std::abs(j) <= zeroZone.height) continue;
            expected++;
            const double g = at(i, j);
            if (!std::isfinite(g)) continue;  // outside the image, or a NaN/Inf pixel
            if ((i & 1) == 0 && (j & 1) == 0) coarse.push_back((int)val.size());
            u.push_back(i); v.push_back(j); val.push_back(g);
        }
    clipped = (int)val.size() < expected;
    return (int)val.size() >= std::max(25, expected / 2);
}

bool initialiseCorner(const WindowData& w, Point2d offset, double initialSigma, double* p)
{
    // 1. edge directions: two peaks of the histogram of gradient orientations (mod pi),
    //    weighted by the squared gradient magnitude and by closeness to the initial corner
    const int NB = 36;
    double hist[NB] = {0};
    std::vector<double> ang, wt;
    ang.reserve(w.val.size()); wt.reserve(w.val.size());
    const double r2 = 0.25 * (w.halfW * w.halfW + w.halfH * w.halfH);
    for (size_t n = 0; n < w.val.size(); n++)
    {
        const int i = (int)w.u[n], j = (int)w.v[n];
        // Sobel gradient (smooths across the derivative, robust to noise)
        const double gx = (w.at(i + 1, j - 1) + 2 * w.at(i + 1, j) + w.at(i + 1, j + 1)) -
                          (w.at(i - 1, j - 1) + 2 * w.at(i - 1, j) + w.at(i - 1, j + 1));
        const double gy = (w.at(i - 1, j + 1) + 2 * w.at(i, j + 1) + w.at(i + 1, j + 1)) -
                          (w.at(i - 1, j - 1) + 2 * w.at(i, j - 1) + w.at(i + 1, j - 1));
        if (!std::isfinite(gx) || !std::isfinite(gy)) continue;
        const double mag2 = gx * gx + gy * gy;
        if (mag2 <= 0) continue;
        const double dx = i - offset.x, dy = j - offset.y;
        // squared magnitude: edges stand out of the noise floor by their SNR squared
        const double weight = mag2 * std::exp(-0.5 * (dx * dx + dy * dy) / r2);
        double a = std::atan2(gy, gx);
        if (a < 0) a += kPi;
        if (a >= kPi) a -= kPi;
        ang.push_back(a); wt.push_back(weight);
        hist[std::min(NB - 1, (int)(a / kPi * NB))] += weight;
    }
    double smooth[NB];
    for (int b = 0; b < NB; b++)
        smooth[b] = hist[(b + NB - 1) % NB] + 2 * hist[b] + hist[(b + 1) % NB];
    int b1 = (int)(std::max_element(smooth, smooth + NB) - smooth);
    // second peak at least 20 degrees away from the first
    int b2 = -1;
    for (int b = 0; b < NB; b++)
    {
        int d = std::abs(b - b1); d = std::min(d, NB - d);
        if (d < 4) continue;
        if (b2 < 0 || smooth[b] > smooth[b2]) b2 = b;
    }
    if (!(smooth[b1] > 0) || b2 < 0 || smooth[b2] < 0.08 * smooth[b1])
        return false;  // a single edge or no structure
    // refine each peak by the weighted circular mean (doubled angles) of the nearby orientations
    double normals[2];
    for (int q = 0; q < 2; q++)
    {
        const double centre = ((q == 0 ? b1 : b2) + 0.5) * kPi / NB;
        double sc = 0, ss = 0;
        for (size_t n = 0; n < ang.size(); n++)
        {
            double d = ang[n] - centre;
            d -= kPi * std::floor(d / kPi + 0.5);
            if (std::abs(d) > 2.0 * kPi / NB) continue;
            sc += wt[n] * std::cos(2 * ang[n]); ss += wt[n] * std::sin(2 * ang[n]);
        }
        normals[q] = 0.5 * std::atan2(ss, sc);
    }
    // an edge with normal angle phi has inclination phi + pi/2; order alpha < beta < alpha + pi
    double alpha = normals[0] + 0.5 * kPi, beta = normals[1] + 0.5 * kPi;
    alpha -= kPi * std::floor(alpha / kPi);
    beta -= kPi * std::floor(beta / kPi);
    if (beta < alpha) beta += kPi;

    // 2. gain and offset: regression of the pixels far from both edges on sgn(chi_a) sgn(chi_b)
    const double sa = std::sin(alpha), ca = std::cos(alpha), sb = std::sin(beta), cb = std::cos(beta);
    double s1 = 0, ss = 0, sv = 0, ssv = 0; int cnt = 0;
    for (int pass = 0; pass < 2 && cnt < 10; pass++)
    {
        const double margin = pass == 0 ? 2.0 : 0.0;
        s1 = ss = sv = ssv = 0; cnt = 0;
        for (size_t n = 0; n < w.val.size(); n++)
        {
            const double du = w.u[n] - offset.x, dv = w.v[n] - offset.y;
            const double a = du * sa - dv * ca, b = du * sb - dv * cb;
            if (std::abs(a) < margin || std::abs(b) < margin) continue;
            const double s = (a > 0) == (b > 0) ? 1.0 : -1.0;
            s1 += 1; ss += s; sv += w.val[n]; ssv += s * w.val[n]; cnt++;
        }
    }
    const double det = s1 * s1 - ss * ss;  // sum(s^2) = s1
    if (cnt < 10 || !(std::abs(det) > 1e-9 * s1 * s1))
        return false;
    const double lambda = (s1 * ssv - ss * sv) / det;
    const double kappa = (sv - lambda * ss) / s1;

    p[P_X] = offset.x; p[P_Y] = offset.y;
    p[P_ALPHA] = alpha; p[P_BETA] = beta;
    p[P_SIGMA] = initialSigma;
    p[P_GAIN] = lambda; p[P_OFFSET] = kappa;
    return true;
}

namespace {

//! normal equations of the model at f over the pixels idx of the window (all pixels if idx is empty)
void accumulate(const CornerFrame& f, const PixelQuadrature& quad, const WindowData& w,
                const std::vector<int>& idx, Normal& ne)
{
    // upper triangle of J^T J, row by row, and J^T r
    double A[NPARAMS * (NPARAMS + 1) / 2] = {0}, g[NPARAMS] = {0}, cost = 0;
    // pixels far from both edges have J = (0, 0, 0, 0, 0, C, 1), C = +-1: summed apart
    double n0 = 0, c0 = 0, r0 = 0, cr0 = 0;
    const bool single = quad.weights.size() == 1;
    const double lambda = f.p[P_GAIN], kappa = f.p[P_OFFSET];
    const int N = idx.empty() ? (int)w.val.size() : (int)idx.size();
    double J[NPARAMS];
    for (int m = 0; m < N; m++)
    {
        const int n = idx.empty() ? m : idx[m];
        double r;
        if (single)
        {
            int tier;
            const double C = f.eval(w.u[n], w.v[n], J, &tier);
            r = kappa + lambda * C - w.val[n];
            cost += r * r;
            if (tier == 0)
            {
                n0 += 1; c0 += C; r0 += r; cr0 += C * r;
                continue;
            }
            for (int i = 0; i < NGEOM; i++) J[i] *= lambda;
            J[P_GAIN] = C; J[P_OFFSET] = 1;
        }
        else
        {
            r = modelAt(f, quad, w.u[n], w.v[n], J) - w.val[n];
            cost += r * r;
        }
        for (int i = 0, q = 0; i < NPARAMS; i++)
        {
            const double Ji = J[i];
            g[i] += Ji * r;
            for (int j = i; j < NPARAMS; j++) A[q++] += Ji * J[j];
        }
    }
    for (int i = 0, q = 0; i < NPARAMS; i++)
        for (int j = i; j < NPARAMS; j++, q++)
            ne.A(i, j) = ne.A(j, i) = A[q];
    ne.A(P_GAIN, P_GAIN) += n0; ne.A(P_GAIN, P_OFFSET) += c0; ne.A(P_OFFSET, P_GAIN) += c0;
    ne.A(P_OFFSET, P_OFFSET) += n0;
    for (int i = 0; i < NPARAMS; i++) ne.g[i] = g[i];
    ne.g[P_GAIN] += cr0; ne.g[P_OFFSET] += r0;
    ne.cost = cost;
}

struct Stage
{
    int status = CORNER_MAX_ITER;
    int iterations = 0;
};

/** Levenberg–Marquardt on the pixels idx, from p (updated in place) for at most maxIters steps,
stopping when the corner moves by less than eps. ne receives the normal equations at the final p. */
Stage lmStage(const WindowData& w, const std::vector<int>& idx, const FitSettings& s, const PixelQuadrature& quad,
              Point2d offset, int maxIters, double eps, double* p, Normal& ne)
{
    Stage st;
    CornerFrame f;
    if (!f.set(s.params.model, p, s.params.tanhRho)) { st.status = CORNER_DEGENERATE; return st; }
    accumulate(f, quad, w, idx, ne);
    st.iterations = 1;
    const double maxSigma = std::max(w.halfW, w.halfH);
    double mu = s.params.lmDamping;
    int rejects = 0;
    Normal trial;
    for (int it = 0; it < maxIters; it++)
    {
        // damped Gauss–Newton step: (A + mu diag(A)) delta = -g
        Mat7 M = ne.A;
        for (int i = 0; i < NPARAMS; i++) M(i, i) += mu * std::max(ne.A(i, i), 1e-12);
        const Vec7 delta = M.ldlt().solve(-ne.g);
        double pn[NPARAMS];
        for (int i = 0; i < NPARAMS; i++) pn[i] = p[i] + delta[i];
        const double step2 = delta[P_X] * delta[P_X] + delta[P_Y] * delta[P_Y];
        if (mu <= s.params.lmDamping && step2 <= eps * eps && f.set(s.params.model, pn, s.params.tanhRho))
        {
            // converged: an undamped-enough step below eps is taken without evaluating the
            // model again (as cv::cornerSubPix does); ne stays that of the previous point
            for (int i = 0; i < NPARAMS; i++) p[i] = pn[i];
            st.status = CORNER_CONVERGED;
            return st;
        }
        const double dx = pn[P_X] - offset.x, dy = pn[P_Y] - offset.y;
        const bool inBound = dx * dx + dy * dy <= s.maxShift * s.maxShift;
        bool accepted = false;
        if (delta.allFinite() && inBound && pn[P_SIGMA] > 0.1 && pn[P_SIGMA] < maxSigma &&
            f.set(s.params.model, pn, s.params.tanhRho))
        {
            accumulate(f, quad, w, idx, trial);
            st.iterations++;
            accepted = std::isfinite(trial.cost) && trial.cost <= ne.cost;
        }
        if (!accepted)
        {
            mu *= 10;
            if (++rejects > s.params.lmMaxRejects)
            {
                // no step lowers the cost: at a minimum, unless the steps kept leaving the window
                st.status = inBound ? CORNER_CONVERGED : CORNER_DIVERGED;
                return st;
            }
            continue;
        }
        rejects = 0;
        mu = std::max(mu * 0.1, 1e-10);
        for (int i = 0; i < NPARAMS; i++) p[i] = pn[i];
        ne = trial;
        if (step2 <= eps * eps)
        {
            st.status = CORNER_CONVERGED;
            return st;
        }
    }
    return st;
}

//! Reduces alpha to [0, pi) and beta to [alpha, alpha + pi); each half-turn of one edge flips
//! the sign of sgn(chi_a) sgn(chi_b), which the sign of lambda absorbs.
void canonicalAngles(double& alpha, double& beta, double& lambda)
{
    const double m = std::floor(alpha / kPi);
    alpha -= m * kPi;
    if (std::fmod(std::abs(m), 2.0) == 1.0) lambda = -lambda;
    const double n = std::floor((beta - alpha) / kPi);
    beta -= n * kPi;
    if (std::fmod(std::abs(n), 2.0) == 1.0) lambda = -lambda;
}

} // namespace

void fitCorner(const WindowData& w, Point2d offset, const FitSettings& s, CornerFit& out)
{
    out = CornerFit();
    double p[NPARAMS];
    if (!initialiseCorner(w, offset, s.params.initialSigma, p))
    {
        out.status = CORNER_DEGENERATE;
        return;
    }
    PixelQuadrature quad;
    quad.set(s.params.pixelQuadrature);
    Normal ne;
    int status;
    // coarse stage on a quarter of the pixels (every other row and column) while the corner
    // still moves by more than 0.05 px, then the fine stage on all pixels
    static const std::vector<int> all;
    Stage coarse;
    if ((int)w.coarse.size() >= 50 && s.maxIters > 1)
    {
        coarse = lmStage(w, w.coarse, s, quad, offset, s.maxIters - 1, std::max(s.eps, 0.05), p, ne);
        if (coarse.status == CORNER_DIVERGED || coarse.status == CORNER_DEGENERATE)
        {
            out.status = coarse.status; out.iterations = coarse.iterations;
            return;
        }
    }
    const int fineIters = std::max(1, s.maxIters - std::max(0, coarse.iterations - 1));
    const Stage fine = lmStage(w, all, s, quad, offset, fineIters, s.eps, p, ne);
    status = fine.status;
    out.iterations = coarse.iterations + fine.iterations;
    CornerFrame f;
    if (status == CORNER_DEGENERATE || !f.set(s.params.model, p, s.params.tanhRho))
    {
        out.status = CORNER_DEGENERATE;
        return;
    }

    const int N = (int)w.val.size();
    const double sigma2 = ne.cost / std::max(1, N - NPARAMS);
    if (status == CORNER_DIVERGED)
    {
        out.status = status;
        return;
    }
    // degenerate geometry: shear below ~26 degrees (or above ~154)
    if (std::abs(f.rho) > 0.9)
    {
        out.status = CORNER_DEGENERATE;
        return;
    }
    if (std::abs(p[P_GAIN]) < s.minContrast || std::abs(p[P_GAIN]) < s.params.minSNR * std::sqrt(sigma2))
    {
        out.status = CORNER_LOW_CONTRAST;
        return;
    }
    Mat7 cov = ne.A.ldlt().solve(Mat7::Identity()) * sigma2;
    if (!cov.allFinite() || !(cov(0, 0) >= 0) || !(cov(1, 1) >= 0))
    {
        out.status = CORNER_DEGENERATE;
        return;
    }
    // canonical form: lambda > 0, 0 <= alpha < pi, alpha < beta < alpha + pi
    double alpha = p[P_ALPHA], beta = p[P_BETA], lambda = p[P_GAIN];
    canonicalAngles(alpha, beta, lambda);
    if (lambda < 0)
    {
        // the other quadrant is the bright one: the same corner with the roles of the edges swapped
        std::swap(alpha, beta);
        canonicalAngles(alpha, beta, lambda);
    }
    out.status = (status == CORNER_CONVERGED && w.clipped) ? CORNER_CLIPPED : status;
    out.x = p[P_X]; out.y = p[P_Y];
    out.rmse = std::sqrt(ne.cost / std::max(1, N));
    out.sigma = p[P_SIGMA];
    out.alpha = alpha; out.beta = beta;
    out.gain = lambda; out.offset = p[P_OFFSET];
    out.covXX = cov(0, 0); out.covXY = cov(0, 1); out.covYY = cov(1, 1);
}

}} // namespace cv::subpix

namespace cv {

namespace {

class CornerRefineBody : public ParallelLoopBody
{
public:
    CornerRefineBody(const Mat& img, Point2d* pts, double* res, const subpix::FitSettings& s,
                     Size win, Size zz)
        : img_(img), pts_(pts), res_(res), s_(s), win_(win), zz_(zz) {}

    void operator()(const Range& range) const CV_OVERRIDE
    {
        subpix::WindowData w;
        for (int n = range.start; n < range.end; n++)
        {
            const Point2d c0 = pts_[n];
            double* row = res_ + (size_t)n * CORNER_RESULT_COLS;
            std::fill(row, row + CORNER_RESULT_COLS, 0.0);
            row[CORNER_COL_RMSE] = -1;
            subpix::CornerFit fit;
            if (!(std::isfinite(c0.x) && std::isfinite(c0.y)) || c0.x < 0 || c0.y < 0 ||
                c0.x > img_.cols - 1 || c0.y > img_.rows - 1 || !w.load(img_, c0, win_, zz_))
                fit.status = CORNER_OUTSIDE;
            else
            {
                const Point2d offset(c0.x - w.center.x, c0.y - w.center.y);
                subpix::fitCorner(w, offset, s_, fit);
            }
            row[CORNER_COL_STATUS] = fit.status;
            row[CORNER_COL_ITERATIONS] = fit.iterations;
            if (fit.status >= CORNER_FAILED)
                continue;  // input position kept
            const Point2d c1(w.center.x + fit.x, w.center.y + fit.y);
            pts_[n] = c1;
            row[CORNER_COL_RMSE] = fit.rmse;
            row[CORNER_COL_SIGMA] = fit.sigma;
            row[CORNER_COL_ALPHA] = fit.alpha;
            row[CORNER_COL_BETA] = fit.beta;
            row[CORNER_COL_GAIN] = fit.gain;
            row[CORNER_COL_OFFSET] = fit.offset;
            row[CORNER_COL_COV_XX] = fit.covXX;
            row[CORNER_COL_COV_XY] = fit.covXY;
            row[CORNER_COL_COV_YY] = fit.covYY;
            row[CORNER_COL_SHIFT] = std::sqrt((c1.x - c0.x) * (c1.x - c0.x) + (c1.y - c0.y) * (c1.y - c0.y));
        }
    }

private:
    const Mat& img_;
    Point2d* pts_;
    double* res_;
    const subpix::FitSettings& s_;
    Size win_, zz_;
};

} // namespace

void cornerSubPixModelEx(InputArray _image, InputOutputArray _corners, Size winSize, Size zeroZone,
                         TermCriteria criteria, OutputArray _results, const CornerModelParams& params)
{
    CV_INSTRUMENT_REGION();

    // validate once, up front
    Mat img = _image.getMat();
    CV_Assert(!img.empty() && "cornerSubPixModel: the image is empty");
    const int depth = img.depth(), cn = img.channels();
    CV_CheckType(img.type(), (depth == CV_8U || depth == CV_16U || depth == CV_32F || depth == CV_64F) &&
                 (cn == 1 || cn == 3 || cn == 4),
                 "cornerSubPixModel: the image must be 8U, 16U, 32F or 64F with 1, 3 or 4 channels");
    CV_CheckGE(winSize.width, 2, "cornerSubPixModel: winSize.width must be at least 2");
    CV_CheckGE(winSize.height, 2, "cornerSubPixModel: winSize.height must be at least 2");
    CV_CheckLE(winSize.width * 2 + 1, img.cols, "cornerSubPixModel: the window is wider than the image");
    CV_CheckLE(winSize.height * 2 + 1, img.rows, "cornerSubPixModel: the window is taller than the image");
    CV_CheckLT(zeroZone.width, winSize.width, "cornerSubPixModel: zeroZone must be smaller than winSize");
    CV_CheckLT(zeroZone.height, winSize.height, "cornerSubPixModel: zeroZone must be smaller than winSize");
    CV_Check(params.model, params.model == CORNER_MODEL_EXACT || params.model == CORNER_MODEL_TANH,
             "cornerSubPixModel: unknown CornerModelParams::model");
    CV_Check(params.pixelQuadrature, params.pixelQuadrature >= 1 && params.pixelQuadrature <= 4,
             "cornerSubPixModel: CornerModelParams::pixelQuadrature must be 1..4");
    CV_Check(params.initialSigma, params.initialSigma > 0.1 && params.initialSigma < std::max(winSize.width, winSize.height),
             "cornerSubPixModel: CornerModelParams::initialSigma must be in (0.1, winSize)");
    CV_Check(params.tanhRho, params.tanhRho > 0 && params.tanhRho < 10, "cornerSubPixModel: CornerModelParams::tanhRho must be in (0, 10)");
    CV_Check(params.lmDamping, params.lmDamping >= 0 && params.lmDamping < 1e6, "cornerSubPixModel: CornerModelParams::lmDamping must be in [0, 1e6)");
    CV_Check(params.minSNR, std::isfinite(params.minSNR) && std::isfinite(params.minContrast) && std::isfinite(params.maxShift),
             "cornerSubPixModel: CornerModelParams::minSNR, minContrast and maxShift must be finite");

    Mat cm = _corners.getMat();
    int count = cm.empty() ? 0 : cm.checkVector(2, CV_32F);
    const bool isDouble = count < 0;
    if (isDouble)
        count = cm.checkVector(2, CV_64F);
    CV_Check(count, count >= 0, "cornerSubPixModel: corners must be std::vector<Point2f> or an N×1 / 1×N CV_32FC2 / CV_64FC2 matrix");

    subpix::FitSettings s;
    s.params = params;
    s.maxIters = (criteria.type & TermCriteria::COUNT) ? std::min(std::max(criteria.maxCount, 1), 100) : 100;
    s.eps = (criteria.type & TermCriteria::EPS) ? std::max(criteria.epsilon, 0.0) : 0.0;
    if (!std::isfinite(s.eps)) s.eps = 0;
    s.maxShift = params.maxShift > 0 ? params.maxShift : std::max(2.0, 0.5 * std::min(winSize.width, winSize.height));
    s.minContrast = params.minContrast > 0 ? params.minContrast
                  : depth == CV_8U ? 0.01 * 255 : depth == CV_16U ? 0.01 * 65535 : 0.0;
    s.params.lmMaxRejects = std::max(0, std::min(params.lmMaxRejects, 100));

    std::vector<Point2d> pts(count);
    for (int n = 0; n < count; n++)
        pts[n] = isDouble ? cm.ptr<Point2d>()[n] : Point2d(cm.ptr<Point2f>()[n]);

    Mat results(count, CORNER_RESULT_COLS, CV_64F);
    if (count > 0)
    {
        CornerRefineBody body(img, pts.data(), results.ptr<double>(), s, winSize, zeroZone);
        if (params.useThreads)
            parallel_for_(Range(0, count), body);
        else
            body(Range(0, count));
    }
    for (int n = 0; n < count; n++)
    {
        if (isDouble) cm.ptr<Point2d>()[n] = pts[n];
        else cm.ptr<Point2f>()[n] = Point2f((float)pts[n].x, (float)pts[n].y);
    }
    if (_results.needed())
        results.copyTo(_results);
}

void cornerSubPixModel(InputArray image, InputOutputArray corners, Size winSize, Size zeroZone,
                       TermCriteria criteria)
{
    CV_INSTRUMENT_REGION();
    cornerSubPixModelEx(image, corners, winSize, zeroZone, criteria, noArray(), CornerModelParams());
}

} // namespace cv
