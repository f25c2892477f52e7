// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// cornerSubPixQuad: the four corners of a quadrilateral (a marker's outline) from its four blurred
// edges fitted whole (quad_model.hpp), by the module's Levenberg–Marquardt driver.
#include "precomp.hpp"
#include "corner_fit.hpp"
#include "levenberg_marquardt.hpp"
#include "quad_model.hpp"
#include "gray.hpp"

namespace cv { namespace subpix {

namespace {

// ---- parameters: the 4 corners (x, y), the blur, the 4 edges' offsets kappa and gains lambda
constexpr int NQ = 17;
enum { Q_SIGMA = 8, Q_KAPPA = 9, Q_LAMBDA = 13 };
typedef Eigen::Matrix<double, NQ, 1> QuadVec;
typedef Eigen::Matrix<double, NQ, NQ> QuadMat;

//! the blur the first round's band assumes (px)
constexpr double kQuadStartSigma = 1.5;
//! a band pixel is this many sigmas (plus one pixel) from the other three edges' lines: the blur of
//! an edge is Phi(-3) = 0.1 % of the contrast there, so each pixel sees its own edge alone
constexpr double kQuadMarginSigmas = 3.0;
//! each edge needs at least this many band pixels per pixel of the band's width (a band mostly
//! outside the image, or a quadrilateral too small for its margins, has no line to fit)
constexpr double kQuadMinPixelsPerWidth = 4.0;
//! the largest blur accepted, as a share of halfWidth (a blur as wide as the band has no edge in it)
constexpr double kQuadMaxSigmaShare = 1.0;

//! a pixel of the band about one edge: image coordinates, gray level, edge (0..3: corner e to e + 1),
//! censored (CornerModelParams::censorClipped): +1 at the upper clipping level, -1 at the lower, 0 not
struct BandPixel { float x, y, g; int edge; int side; };

Point2d corner(const QuadVec& q, int i) { return Point2d(q[2 * (i & 3)], q[2 * (i & 3) + 1]); }

//! +1 when the quadrilateral turns positively at every corner ((b - a) x (c - b) > 0 in image
//! coordinates: clockwise on the screen, y down), -1 when negatively, 0 when it is not strictly
//! convex; the inside is where EdgeLine::distance > 0
double orientation(const QuadVec& q)
{
    int pos = 0, neg = 0;
    for (int i = 0; i < 4; i++)
    {
        const Point2d a = corner(q, i), b = corner(q, i + 1), c = corner(q, i + 2);
        const double z = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
        pos += z > 0; neg += z < 0;
    }
    return pos == 4 ? 1.0 : neg == 4 ? -1.0 : 0.0;
}

//! the line of edge e (corner e to e + 1)
EdgeLine edgeLine(const QuadVec& q, int e)
{
    const Point2d a = corner(q, e), b = corner(q, e + 1);
    return EdgeLine(a.x, a.y, b.x, b.y);
}

//! the pixels of gray (its top-left pixel at origin in the image) within halfWidth of an edge's
//! line and at least margin inside the other three: per edge, the pixels that only it blurs
void bandPixels(const Mat& gray, Point origin, const QuadVec& q, double inside, int halfWidth, double margin,
                std::vector<BandPixel>& out)
{
    out.clear();
    const EdgeLine line[4] = {edgeLine(q, 0), edgeLine(q, 1), edgeLine(q, 2), edgeLine(q, 3)};
    for (int r = 1; r < gray.rows - 1; r++)  // (a one-pixel rim for the noise operator)
    {
        const float* row = gray.ptr<float>(r);
        for (int c = 1; c < gray.cols - 1; c++)
        {
            const double x = origin.x + c, y = origin.y + r;
            double d[4];
            for (int e = 0; e < 4; e++) d[e] = line[e].distance(x, y, inside);
            for (int e = 0; e < 4; e++)
            {
                if (std::abs(d[e]) > halfWidth) continue;
                bool alone = true;
                for (int o = 1; o < 4; o++) alone = alone && d[(e + o) & 3] >= margin;
                if (alone && std::isfinite(row[c])) out.push_back(BandPixel{(float)x, (float)y, row[c], e, 0});
            }
        }
    }
}

//! the censored likelihood's levels and noise (as WindowData's: the true gray level of a pixel at
//! the upper clipping level is above high, at the lower below low)
struct QuadCensoring { bool on = false; double low = 0, high = 0, noise = 1; };

//! the least-squares problem of the four edges over the band (levenbergMarquardt's interface); the
//! censored pixels' terms those of the corner fit's Tobit likelihood (accumulateCensored)
struct QuadProblem
{
    typedef QuadVec Vec;
    //! rss: the squared residuals of the pixels not censored (cost: with the censored terms)
    struct Normal { QuadMat A; QuadVec g; double cost = 0, rss = 0; };
    const std::vector<BandPixel>& px;
    double inside;
    QuadVec start;
    double maxShift;
    const QuadCensoring& cens;

    bool accumulate(const QuadVec& q, Normal& ne) const
    {
        // per edge, the 7 x 7 block of its parameters (its two corners, the blur, its levels),
        // then added into the whole
        double A[4][7][7] = {}, g[4][7] = {};
        const EdgeLine line[4] = {edgeLine(q, 0), edgeLine(q, 1), edgeLine(q, 2), edgeLine(q, 3)};
        ne.cost = ne.rss = 0;
        for (const BandPixel& p : px)
        {
            const int e = p.edge;
            const EdgeSample m = edgeSample(p.x, p.y, line[e], inside, q[Q_SIGMA], q[Q_KAPPA + e], q[Q_LAMBDA + e]);
            const double J[7] = {m.da[0], m.da[1], m.db[0], m.db[1], m.dsigma, m.dkappa, m.dlambda};
            double r = m.value - p.g, w = 1;
            if (cens.on && p.side != 0)
            {
                // a censored pixel: the residual m(t) s toward the level, its weight m (m + t)
                const double sn = cens.noise, t = p.side > 0 ? (m.value - cens.high) / sn : (cens.low - m.value) / sn;
                double logPhi, mills;
                logPhiMills(t, logPhi, mills);
                r = p.side > 0 ? -sn * mills : sn * mills;
                w = std::min(std::max(mills * (mills + t), 0.0), 1.0);
                ne.cost -= 2 * sn * sn * logPhi;
            }
            else
            {
                ne.cost += r * r;
                ne.rss += r * r;
            }
            for (int i = 0; i < 7; i++)
            {
                g[e][i] += J[i] * r;
                for (int j = 0; j <= i; j++) A[e][i][j] += w * J[i] * J[j];
            }
        }
        ne.A.setZero(); ne.g.setZero();
        for (int e = 0; e < 4; e++)
        {
            const int b = (e + 1) & 3;
            const int idx[7] = {2 * e, 2 * e + 1, 2 * b, 2 * b + 1, Q_SIGMA, Q_KAPPA + e, Q_LAMBDA + e};
            for (int i = 0; i < 7; i++)
            {
                ne.g[idx[i]] += g[e][i];
                for (int j = 0; j < i; j++) { ne.A(idx[i], idx[j]) += A[e][i][j]; ne.A(idx[j], idx[i]) += A[e][i][j]; }
                ne.A(idx[i], idx[i]) += A[e][i][i];
            }
        }
        return std::isfinite(ne.cost);
    }
    QuadVec step(const Normal& ne, double mu) const { return dampedStep<NQ>(ne.A, ne.g, mu, (1u << NQ) - 1); }
    QuadVec update(const QuadVec& q, const QuadVec& d) const { return q + d; }
    bool evaluable(const QuadVec& q) const { return q.allFinite() && q[Q_SIGMA] > kMinSigma && orientation(q) == inside; }
    bool inBound(const QuadVec& q) const
    {
        bool in = true;
        for (int i = 0; i < 4; i++) in = in && norm(corner(q, i) - corner(start, i)) <= maxShift;
        return in;
    }
    bool admissible(const QuadVec& q, const QuadVec& d) const { return d.allFinite() && evaluable(q); }
    //! the largest move of a corner (what criteria.epsilon bounds, as in cv::cornerSubPix)
    double stepSize2(const QuadVec&, const QuadVec& d) const
    {
        double m = 0;
        for (int i = 0; i < 4; i++) m = std::max(m, d[2 * i] * d[2 * i] + d[2 * i + 1] * d[2 * i + 1]);
        return m;
    }
    //! a step below eps ends the iterations whatever it predicts
    double maxSettledDecrease(const Normal&) const { return std::numeric_limits<double>::infinity(); }
    //! after a step taken unevaluated, the normal equations evaluated there (the fit's RMSE and
    //! covariance are those at its corners)
    void linearised(const QuadVec& q, double, Normal& ne) const { accumulate(q, ne); }
};

//! each edge's offset and gain by linear regression of its band's gray levels on 2 Phi(s / sigma) - 1
void edgeLevels(const std::vector<BandPixel>& px, double inside, QuadVec& q)
{
    double n[4] = {0}, sf[4] = {0}, sff[4] = {0}, sg[4] = {0}, sfg[4] = {0};
    const EdgeLine line[4] = {edgeLine(q, 0), edgeLine(q, 1), edgeLine(q, 2), edgeLine(q, 3)};
    for (const BandPixel& p : px)
    {
        const double f = 2 * normCdf(line[p.edge].distance(p.x, p.y, inside) / q[Q_SIGMA]) - 1;
        n[p.edge] += 1; sf[p.edge] += f; sff[p.edge] += f * f; sg[p.edge] += p.g; sfg[p.edge] += f * p.g;
    }
    for (int e = 0; e < 4; e++)
    {
        const double det = n[e] * sff[e] - sf[e] * sf[e];
        if (!(det > 0)) continue;  // (the band check rejects such an edge)
        q[Q_LAMBDA + e] = (n[e] * sfg[e] - sf[e] * sg[e]) / det;
        q[Q_KAPPA + e] = (sg[e] - q[Q_LAMBDA + e] * sf[e]) / n[e];
    }
}

//! true when every edge has enough band pixels
bool bandComplete(const std::vector<BandPixel>& px, int halfWidth)
{
    int n[4] = {0, 0, 0, 0};
    for (const BandPixel& p : px) n[p.edge]++;
    const double need = kQuadMinPixelsPerWidth * (2 * halfWidth + 1);
    return n[0] >= need && n[1] >= need && n[2] >= need && n[3] >= need;
}

//! half the range of the band's gray levels
double bandHalfRange(const std::vector<BandPixel>& px)
{
    float lo = HUGE_VALF, hi = -HUGE_VALF;
    for (const BandPixel& p : px) { lo = std::min(lo, p.g); hi = std::max(hi, p.g); }
    return 0.5 * ((double)hi - lo);
}

//! the noise level of the band's pixels (Immerkaer's operator on the gray patch), not where a pixel
//! of the 3 x 3 neighbourhood is at a clipping level (lo, hi: a clipped plateau is flat)
double bandNoise(const Mat& gray, Point origin, const std::vector<BandPixel>& px, float lo, float hi)
{
    std::vector<float> resp;
    resp.reserve(px.size());
    for (const BandPixel& p : px)
    {
        const int r = (int)p.y - origin.y, c = (int)p.x - origin.x;
        const float* rows[3] = {gray.ptr<float>(r - 1) + c, gray.ptr<float>(r) + c, gray.ptr<float>(r + 1) + c};
        bool clip = false;
        for (int j = 0; j < 3; j++)
            for (int i = -1; i <= 1; i++) clip = clip || clipSide(rows[j][i], lo, hi) != 0;
        const float x = immerkaerResponse(rows[0], rows[1], rows[2]);
        if (std::isfinite(x) && !clip) resp.push_back(std::abs(x));
    }
    return noiseFromResponses(resp);
}

/** The band's pixels at the clipping levels of s (BandPixel::side) and the censored likelihood's
levels and noise (WindowData::censor's rules: clipSide, censorable, FitSettings::censorRounding and
censorNoiseFloor; the noise of the band away from the clipped pixels); off when none is clipped. */
QuadCensoring censorBand(const Mat& gray, Point origin, const FitSettings& s, double halfRange, std::vector<BandPixel>& px)
{
    QuadCensoring c;
    int n = 0;
    for (BandPixel& p : px)
    {
        p.side = clipSide(p.g, s.clipLow, s.clipHigh);
        n += p.side == 0;
    }
    if (!censorable(n, (int)px.size())) return c;
    c.low = s.clipLow + s.censorRounding(); c.high = s.clipHigh - s.censorRounding();
    c.noise = std::max(bandNoise(gray, origin, px, s.clipLow, s.clipHigh), s.censorNoiseFloor(halfRange));
    c.on = c.noise > 0 && std::isfinite(c.noise);
    return c;
}

//! the result of one quadrilateral
struct QuadFit
{
    int status = CORNER_OUTSIDE;
    int evaluations = 0, pixels = 0;
    QuadVec q = QuadVec::Zero();
    double rmse = -1, noise = 0;
    double cov[4][3] = {{0}};  // per corner: xx, xy, yy
    double inside = 0;
};

//! the gray patch a band's pixels come from (CV_32F) and its top-left pixel in the image
struct BandImage
{
    const Mat& gray;
    Point origin;
};

//! the fit's status: the driver's, then does the model explain the band (the blur, the edges'
//! levels, the boundary, the residual against the band's own noise)?
int quadCheck(const QuadFit& f, const QuadProblem& pb, LMStatus lm, double halfRange, const FitSettings& s,
              int halfWidth, const BandImage& band, double& noise)
{
    if (lm == LM_INVALID) return CORNER_DEGENERATE;
    if (lm == LM_DIVERGED) return CORNER_DIVERGED;
    if (halfRange < s.minContrast) return CORNER_LOW_CONTRAST;  // a flat band: no edge to fit
    const QuadVec& q = f.q;
    if (q[Q_SIGMA] < kMinSampledSigma || q[Q_SIGMA] > kQuadMaxSigmaShare * halfWidth) return CORNER_MODEL_MISMATCH;
    // one region against its surround: every edge of the same polarity, within the band's range
    double minGain = HUGE_VAL;
    for (int e = 0; e < 4; e++)
    {
        const double g = q[Q_LAMBDA + e];
        if (g * q[Q_LAMBDA] <= 0 || std::abs(g) > kMaxGainOverRange * halfRange) return CORNER_MODEL_MISMATCH;
        minGain = std::min(minGain, std::abs(g));
    }
    if (minGain < s.minContrast) return CORNER_LOW_CONTRAST;
    for (int i = 0; i < 4; i++)
        if (norm(corner(q, i) - corner(pb.start, i)) >= kBoundaryShare * pb.maxShift) return CORNER_MODEL_MISMATCH;
    // residual: as the corner fit's check (corner_check.cpp), on the band's pixels
    if (!residualBelowFloor(f.rmse, minGain, halfRange))
    {
        noise = bandNoise(band.gray, band.origin, pb.px, s.clipLow, s.clipHigh);
        if (!residualWithinNoiseLevel(f.rmse, f.pixels, noise, s.quantNoise, minGain))
            return CORNER_MODEL_MISMATCH;
    }
    return lm == LM_MAX_ITER ? CORNER_MAX_ITER : CORNER_CONVERGED;
}

//! the fit of one quadrilateral (corners c, image coordinates) on the gray patch (clipped: by the
//! image border)
QuadFit fitQuad(const Mat& gray, Point origin, bool clipped, const Point2d* c, int halfWidth, const FitSettings& s)
{
    QuadFit f;
    QuadVec q = QuadVec::Zero();
    for (int i = 0; i < 4; i++) { q[2 * i] = c[i].x; q[2 * i + 1] = c[i].y; }
    if (!q.allFinite()) return f;  // CORNER_OUTSIDE
    f.inside = orientation(q);
    if (f.inside == 0) { f.status = CORNER_DEGENERATE; return f; }
    q[Q_SIGMA] = s.params.initialSigma > 0 ? s.params.initialSigma : kQuadStartSigma;

    std::vector<BandPixel> px;
    QuadCensoring cens;
    QuadProblem pb{px, f.inside, q, s.maxShift, cens};
    LMSettings lms;
    lms.maxIters = s.maxIters;
    lms.eps = s.eps;
    lms.mu = s.params.lmDamping;
    lms.maxRejects = s.params.lmMaxRejects;
    LMResult lm;
    QuadProblem::Normal ne;
    // two rounds: the band from the input corners and the starting blur, then from the first
    // round's corners and blur (the margins follow the blur)
    for (int round = 0; round < 2; round++)
    {
        const double margin = kQuadMarginSigmas * q[Q_SIGMA] + 1;
        bandPixels(gray, origin, q, f.inside, halfWidth, margin, px);
        if (!bandComplete(px, halfWidth))
        {
            // (too little of the band in the image, or a quadrilateral too small for its margins;
            // after the first round: a blur that widened the margins past the edges)
            f.status = round > 0 ? CORNER_MODEL_MISMATCH : clipped ? CORNER_OUTSIDE : CORNER_DEGENERATE;
            return f;
        }
        if (round == 0) edgeLevels(px, f.inside, q);
        cens = censorBand(gray, origin, s, bandHalfRange(px), px);
        lm = levenbergMarquardt(pb, q, ne, lms);
        f.evaluations += lm.evaluations;
        if (lm.status == LM_INVALID || lm.status == LM_DIVERGED) break;
    }
    f.q = q;
    f.pixels = 0;  // (those not censored: the residual's)
    for (const BandPixel& p : px) f.pixels += !cens.on || p.side == 0;
    f.rmse = std::sqrt(ne.rss / std::max(f.pixels, 1));
    f.status = quadCheck(f, pb, lm.status, bandHalfRange(px), s, halfWidth, BandImage{gray, origin}, f.noise);
    if (f.status >= CORNER_FAILED) return f;
    // covariance of the corners: s^2 (J^T J)^-1, s^2 = rss / (N - NQ)
    const FreeCholesky<NQ> chol(ne.A, (1u << NQ) - 1);
    if (!chol.ok) { f.status = CORNER_DEGENERATE; return f; }
    const double s2 = ne.rss / std::max(f.pixels - NQ, 1);
    for (int i = 0; i < 4; i++)
    {
        QuadVec ex = QuadVec::Zero(), ey = QuadVec::Zero();
        ex[2 * i] = 1; ey[2 * i + 1] = 1;
        const QuadVec cx = chol.solve(ex), cy = chol.solve(ey);
        f.cov[i][0] = s2 * cx[2 * i]; f.cov[i][1] = s2 * cx[2 * i + 1]; f.cov[i][2] = s2 * cy[2 * i + 1];
    }
    return f;
}

//! the L-corner angles of corner i (result columns alpha, beta): the wedge chi(alpha) > 0,
//! chi(beta) > 0 is the quadrilateral's inside (chi: corner_model.hpp), alpha along the edge to
//! the next corner, beta along the edge from the previous one
void cornerAngles(const QuadVec& q, int i, double inside, double& alpha, double& beta)
{
    auto angle = [inside](Point2d d) {
        // chi(w) = -inside * s along the direction w: the inside is chi > 0 for w + pi when inside = +1
        double w = std::atan2(d.y, d.x) + (inside > 0 ? CV_PI : 0.0);
        w = std::fmod(w, 2 * CV_PI);
        return w < 0 ? w + 2 * CV_PI : w;
    };
    alpha = angle(corner(q, i + 1) - corner(q, i));
    beta = angle(corner(q, i) - corner(q, i + 3));
}

void writeRows(const QuadFit& f, const Point2d* c0, double* rows)
{
    for (int i = 0; i < 4; i++)
    {
        double* row = rows + i * CORNER_RESULT_COLS;
        std::fill(row, row + CORNER_RESULT_COLS, 0.0);
        row[CORNER_COL_STATUS] = f.status;
        row[CORNER_COL_RMSE] = -1;
        row[CORNER_COL_ITERATIONS] = f.evaluations;
        row[CORNER_COL_TYPE] = -1;
        row[CORNER_COL_NOISE] = f.noise;
        if (f.status >= CORNER_FAILED) continue;
        const int prev = (i + 3) & 3;
        row[CORNER_COL_RMSE] = f.rmse;
        row[CORNER_COL_SIGMA] = f.q[Q_SIGMA];
        cornerAngles(f.q, i, f.inside, row[CORNER_COL_ALPHA], row[CORNER_COL_BETA]);
        row[CORNER_COL_GAIN] = 0.5 * (f.q[Q_LAMBDA + i] + f.q[Q_LAMBDA + prev]);
        row[CORNER_COL_OFFSET] = 0.5 * (f.q[Q_KAPPA + i] + f.q[Q_KAPPA + prev]);
        row[CORNER_COL_COV_XX] = f.cov[i][0];
        row[CORNER_COL_COV_XY] = f.cov[i][1];
        row[CORNER_COL_COV_YY] = f.cov[i][2];
        row[CORNER_COL_SHIFT] = norm(corner(f.q, i) - c0[i]);
        row[CORNER_COL_TYPE] = CORNER_TYPE_L;
    }
}

//! the gray patch (CV_32F) of the image around the quadrilateral and its band; origin: its top-left
//! pixel; clipped: the image border cut it
Mat bandPatch(const Mat& img, const Point2d* c, int halfWidth, Point& origin, bool& clipped)
{
    double x0 = HUGE_VAL, y0 = HUGE_VAL, x1 = -HUGE_VAL, y1 = -HUGE_VAL;
    for (int i = 0; i < 4; i++)
    {
        x0 = std::min(x0, c[i].x); x1 = std::max(x1, c[i].x);
        y0 = std::min(y0, c[i].y); y1 = std::max(y1, c[i].y);
    }
    // (clipped to the image in double first: corners far outside it do not overflow an int)
    const double pad = halfWidth + 2;
    clipped = x0 - pad < 0 || y0 - pad < 0 || x1 + pad > img.cols - 1 || y1 + pad > img.rows - 1;
    x0 = std::max(x0 - pad, 0.0); y0 = std::max(y0 - pad, 0.0);
    x1 = std::min(x1 + pad, img.cols - 1.0); y1 = std::min(y1 + pad, img.rows - 1.0);
    if (!(x0 <= x1 && y0 <= y1)) return Mat();
    const Rect r(Point(cvFloor(x0), cvFloor(y0)), Point(cvCeil(x1) + 1, cvCeil(y1) + 1));
    origin = r.tl();
    return subpix::grayPatch(img, r);
}

} // namespace

}} // namespace cv::subpix

namespace cv {

void cornerSubPixQuad(InputArray _image, InputOutputArray _corners, int halfWidth, TermCriteria criteria,
                      OutputArray _results, const CornerModelParams& params)
{
    CV_INSTRUMENT_REGION();
    const Mat img = _image.getMat();
    subpix::checkImageAndParams(img, params, "cornerSubPixQuad");
    CV_CheckGE(halfWidth, 2, "cornerSubPixQuad: halfWidth must be at least 2");
    CV_Check(params.initialSigma, params.initialSigma <= 0 || (params.initialSigma > subpix::kMinSigma && params.initialSigma < halfWidth),
             "cornerSubPixQuad: CornerModelParams::initialSigma must be <= 0 (1.5 px) or in (0.1, halfWidth)");
    subpix::CallerCorners corners(_corners);
    const int count = corners.count;
    CV_Check(count, count >= 0 && count % 4 == 0,
             "cornerSubPixQuad: corners must be 4 points per quadrilateral (std::vector<Point2f>, or an N×1 / 1×N CV_32FC2 / CV_64FC2 matrix)");

    // the corner fit's settings; the shift limit the band's half-width (a line that far off still
    // lies in the band, and the second round's band follows it)
    const subpix::FitSettings s = subpix::fitSettings(img.depth(), criteria, std::max(2.0, (double)halfWidth), params);

    const int quads = count / 4;
    const std::vector<Point2d>& pts = corners.pts;
    Mat results(count, CORNER_RESULT_COLS, CV_64F);
    std::vector<Point2d> out(pts);
    auto body = [&](const Range& range) {
        for (int k = range.start; k < range.end; k++)
        {
            const Point2d* c = &pts[4 * k];
            subpix::QuadFit f;
            bool finite = true;
            for (int i = 0; i < 4; i++) finite = finite && std::isfinite(c[i].x) && std::isfinite(c[i].y);
            Point origin;
            bool clipped = true;
            const Mat gray = finite ? subpix::bandPatch(img, c, halfWidth, origin, clipped) : Mat();
            if (!gray.empty()) f = subpix::fitQuad(gray, origin, clipped, c, halfWidth, s);
            subpix::writeRows(f, c, results.ptr<double>(4 * k));
            if (f.status < CORNER_FAILED)  // (else the input kept)
                for (int i = 0; i < 4; i++) out[4 * k + i] = subpix::corner(f.q, i);
        }
    };
    if (params.useThreads) parallel_for_(Range(0, quads), body);
    else body(Range(0, quads));
    corners.writeBack(out);
    if (_results.needed())
    {
        _results.create(count, CORNER_RESULT_COLS, CV_64F);  // (0 x CORNER_RESULT_COLS for no corners)
        if (count > 0) results.copyTo(_results);
    }
}

} // namespace cv
