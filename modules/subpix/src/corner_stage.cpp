// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The fit's schedule: the Levenberg–Marquardt stages (levenberg_marquardt.hpp) on the coarse grid
// and on all pixels, the final step, the illumination and curvature tests, the covariance.
#include "precomp.hpp"
#include "corner_stage.hpp"
#include "levenberg_marquardt.hpp"

namespace cv { namespace subpix {

//! CORNER_LIGHT_AUTO frees an illumination plane when it lowers the cost by this many residual
//! variances: chi^2 with 2 degrees of freedom at p = 0.01 (a plane freed where the light is even
//! costs position variance, one left out where a ramp is a bias: ablation.md row kLightPlaneChi2)
SUBPIX_THRESHOLD(double, kLightPlaneChi2, 9.21);

namespace {

/** The illumination planes the window shows (CORNER_LIGHT_AUTO), from the normal equations ne
(with the planes' rows) near the fit with the parameters free: the offset plane, then the gain
plane, each freed when the decrease of the cost it adds to a Gauss–Newton step is significant
(a score test: chi^2 with 2 degrees of freedom in units of the residual variance). The decrease
g_M^T A_MM^-1 g_M of a leading set M of parameters is |L_M^-1 g_M|^2 with the Cholesky factor of
all of them, whose order is the free ones, the offset plane, the gain plane (P_*): one factorisation.
lowFrequency: the noise's low-frequency density over its variance (1: white noise; NoiseLags). */
unsigned lightPlanes(const Normal& ne, unsigned free, double lowFrequency)
{
    const FreeCholesky<NPARAMS> chol(ne.A, free | FREE_PLANES);
    if (!chol.ok) return free;
    const int nf = chol.n - 4;  // the free parameters come first, then P_OFFSET_U, P_OFFSET_V, P_GAIN_U, P_GAIN_V
    double y[NPARAMS], dec[3] = {0, 0, 0};  // decrease with the free ones, + offset plane, + both planes
    chol.forward(ne.g, y);
    for (int i = 0; i < chol.n; i++)
        for (int m = i < nf ? 0 : i < nf + 2 ? 1 : 2; m < 3; m++) dec[m] += y[i] * y[i];
    const double var = std::max(ne.rss - dec[2], 0.0) / std::max(1, ne.n - chol.n);
    if (!(var > 0)) return free;
    const double t = kLightPlaneChi2 * var * lowFrequency;
    if (!(dec[1] - dec[0] > t)) return free;
    return free | FREE_OFFSET_PLANE | (dec[2] - dec[1] > t ? (unsigned)FREE_GAIN_PLANE : 0u);
}

//! a step of the corner below eps ends a stage only when the cost decrease it predicts is at most
//! this many residual variances (the variance at the current point: an upper bound far from the
//! optimum): a small step of the corner may still change the blur a lot
//! (ablation.md row kSettledChi2)
SUBPIX_THRESHOLD(double, kSettledChi2, 50.0);

struct Stage
{
    int status = CORNER_MAX_ITER;
    int iterations = 0;
};

//! one stage of the fit as a problem of the Levenberg–Marquardt driver: the model of one corner
//! type over the stage's pixels, the free parameters free, the corner within maxShift of offset
struct CornerProblem
{
    typedef VecP Vec;
    struct State { double p[NPARAMS]; };
    const FitSettings& s;
    StageData& sd;
    const PixelQuadrature& quad;
    int shape;
    unsigned free;
    Point2d offset;
    double maxSigma;  // the blur stays below the window's half-size
    int model;        // CornerModelType
    double minSigma;  // and above kMinSigma (kCoarseMinSigma on the coarse grid)
    bool finalStep;   // the final step (ModelFit::finalStep): its own bounds and settled rule

    bool set(CornerModel& f, const State& x) const { return f.set(model, x.p, s.params.tanhRho, shape); }
    bool accumulate(const State& x, Normal& ne) const
    {
        CornerModel f;
        if (!set(f, x)) return false;
        subpix::accumulate(f, quad, sd, ne, free);
        return true;
    }
    Vec step(const Normal& ne, double mu) const { return dampedStep<NPARAMS>(ne.A, ne.g, mu, free); }
    State update(const State& x, const Vec& d) const
    {
        State xn;
        for (int i = 0; i < NPARAMS; i++) xn.p[i] = x.p[i] + d[i];
        return xn;
    }
    //! (the final step also keeps the blur above minSigma and every parameter finite)
    bool evaluable(const State& x) const
    {
        if (!finalStep) return CornerModel::admissible(x.p);
        return std::all_of(x.p, x.p + NPARAMS, [](double v) { return std::isfinite(v); }) &&
               x.p[P_SIGMA] > minSigma && CornerModel::admissible(x.p);
    }
    bool inBound(const State& x) const
    {
        const double dx = x.p[P_X] - offset.x, dy = x.p[P_Y] - offset.y;
        return dx * dx + dy * dy <= s.maxShift * s.maxShift;
    }
    bool admissible(const State& x, const Vec& d) const
    {
        return d.allFinite() && x.p[P_SIGMA] > minSigma && x.p[P_SIGMA] < maxSigma;
    }
    //! the corner's move
    double stepSize2(const State&, const Vec& d) const { return d[P_X] * d[P_X] + d[P_Y] * d[P_Y]; }
    //! kSettledChi2 residual variances: a stage's of its pixels at the current point (the cost over
    //! the degrees of freedom); the final step's of the uncensored pixels, and only with censored
    //! pixels (whose Tobit terms are far from the linearised model's quadratic)
    double maxSettledDecrease(const Normal& ne) const
    {
        if (!finalStep) return kSettledChi2 / std::max(1, sd.n - freeCount(free)) * ne.cost;
        return sd.x.n > 0 ? kSettledChi2 * ne.variance(freeCount(free)) : std::numeric_limits<double>::infinity();
    }
    //! the cost after a step taken unevaluated is the linearised one; so is the uncensored pixels'
    //! sum of squares where no pixel is censored (with censored pixels: the one before the step,
    //! the change being the censored terms' too); A and g stay those of the point before
    void linearised(const State&, double change, Normal& ne) const
    {
        ne.cost = std::max(ne.cost + change, 0.0);
        if (sd.x.n == 0) ne.rss = std::max(ne.rss + change, 0.0);
    }
};

//! the fit of one corner in progress: its parameters, the normal equations there, the free ones
struct FitState
{
    double p[NPARAMS];
    Normal ne;
    unsigned free;
    int status = CORNER_MAX_ITER;
    int iterations = 0;
};

/** The fit of one corner type to a window (fitModel): the window w, the stage's pixels and scratch sd,
the settings, the shape (CORNER_TYPE_X or _L), the pixel quadrature, the caller's corner (offset: the
maxShift bound) and the fit in progress (fs); its stages as methods. */
class ModelFit
{
public:
    ModelFit(const WindowData& w_, Point2d offset_, const FitSettings& s_, int shape_, StageData& sd_)
        : w(w_), sd(sd_), s(s_), shape(shape_), quad(sd_.quadrature(s_.params.pixelQuadrature)), offset(offset_) {}
    //! the schedule from the initial parameters p0
    void run(const double* p0, CornerFit& out);

private:
    //! the current stage's pixels (sd) as a problem of the driver, the parameters free
    CornerProblem problem(unsigned free, bool finalStep = false) const
    {
        return CornerProblem{s, sd, quad, shape, free, offset, (double)std::max(w.halfW, w.halfH), s.params.model,
                             sd.coarse ? kCoarseMinSigma : kMinSigma, finalStep};
    }
    Stage stage(int maxIters, double eps, double* p, Normal& ne, unsigned free, bool fromStart = false);
    bool finalStep(bool testLight);
    void curvatureTest(int maxIters);
    void result(CornerFit& out) const;
    void ridgeDeviation(int maxIters, CornerFit& out);

    const WindowData& w;
    StageData& sd;
    const FitSettings& s;
    const int shape;
    const PixelQuadrature& quad;
    const Point2d offset;
    FitState fs;
};

/** Levenberg–Marquardt on the stage's pixels (sd), from p (updated in place) for at most maxIters
steps, stopping when the corner moves by less than eps, the parameters free. ne receives the
normal equations at the final p (after a step below eps, taken unevaluated, the previous point's with
the linearised cost: CornerProblem::linearised). fromStart: p are the
initial values; the stage also stops on the rate test (not with censored pixels: see
CornerProblem::maxSettledDecrease). */
Stage ModelFit::stage(int maxIters, double eps, double* p, Normal& ne, unsigned free, bool fromStart)
{
    const CornerProblem pb = problem(free);
    CornerProblem::State x;
    std::copy(p, p + NPARAMS, x.p);
    LMSettings lm;
    lm.maxIters = maxIters; lm.eps = eps;
    lm.mu = s.params.lmDamping; lm.maxRejects = s.params.lmMaxRejects; lm.rateTest = fromStart && sd.x.n == 0;
    const LMResult r = levenbergMarquardt(pb, x, ne, lm);
    std::copy(x.p, x.p + NPARAMS, p);
    Stage st;
    st.iterations = r.evaluations;
    st.status = r.status == LM_CONVERGED ? (int)CORNER_CONVERGED : r.status == LM_MAX_ITER ? (int)CORNER_MAX_ITER
              : r.status == LM_DIVERGED ? (int)CORNER_DIVERGED : (int)CORNER_DEGENERATE;
    return st;
}

//! Reduces alpha to [0, pi) and beta to [alpha, alpha + pi); each half-turn of one edge flips
//! the sign of sgn(chi_a) sgn(chi_b), which the sign of lambda absorbs, and of that edge's curvature.
void canonicalAngles(double& alpha, double& beta, double& lambda, double& ca, double& cb)
{
    const double m = std::floor(alpha / kPi);
    alpha -= m * kPi;
    if (std::fmod(std::abs(m), 2.0) == 1.0) { lambda = -lambda; ca = -ca; }
    const double n = std::floor((beta - alpha) / kPi);
    beta -= n * kPi;
    if (std::fmod(std::abs(n), 2.0) == 1.0) { lambda = -lambda; cb = -cb; }
}

//! the position block of sigma2 (J^T J)^-1 on the free parameters (two solves with the Cholesky
//! factor); false when J^T J is singular there or the block is not a covariance
bool positionCovariance(const MatP& A, unsigned free, double sigma2, Matx22d& cov)
{
    const FreeCholesky<NPARAMS> chol(A, free);
    if (!chol.ok || chol.idx[0] != P_X || chol.idx[1] != P_Y) return false;
    // (A^-1)_ij = sum_k y_i[k] y_j[k] with y_i the columns of L^-1 of the position's two parameters
    double yx[NPARAMS], yy[NPARAMS], xx = 0, xy = 0, yy2 = 0;
    chol.inverseColumn(0, yx); chol.inverseColumn(1, yy);
    for (int k = 0; k < chol.n; k++) { xx += yx[k] * yx[k]; xy += yx[k] * yy[k]; yy2 += yy[k] * yy[k]; }
    cov = Matx22d(sigma2 * xx, sigma2 * xy, sigma2 * xy, sigma2 * yy2);
    return std::isfinite(cov(0, 0)) && std::isfinite(cov(0, 1)) && std::isfinite(cov(1, 1)) && cov(0, 0) >= 0 && cov(1, 1) >= 0;
}

//! the canonical form of the fitted corner: lambda > 0, 0 <= alpha < pi, alpha < beta < alpha + pi
//! (X); angles in [0, 2 pi) and lambda of either sign (L: a half-turn of an edge moves the wedge)
void canonicalForm(int shape, double& alpha, double& beta, double& lambda, double& ca, double& cb)
{
    if (shape == CORNER_TYPE_L)
    {
        alpha -= 2 * kPi * std::floor(alpha / (2 * kPi));
        beta -= 2 * kPi * std::floor(beta / (2 * kPi));
        return;
    }
    canonicalAngles(alpha, beta, lambda, ca, cb);
    if (lambda < 0)
    {
        // the other quadrant is the bright one: the same corner with the roles of the edges swapped
        std::swap(alpha, beta); std::swap(ca, cb);
        canonicalAngles(alpha, beta, lambda, ca, cb);
    }
}

} // namespace

//! the edges of a fitted corner are at least this far from parallel, |cos(beta - alpha)| (a shear
//! above about 26 degrees): closer, the corner is degenerate
constexpr double kMaxEdgeCos = 0.9;
//! the coarse stage (a quarter of the pixels) runs until the corner moves by less than this (px)
constexpr double kCoarseEps = 0.005;
//! the final step from the coarse solution is taken on the linearised model up to this size (px);
//! a larger one runs the Levenberg–Marquardt iterations on the fine pixels
constexpr double kFinalStep = 0.25;
//! curved edges are kept when the two curvatures lower the cost by this many residual variances:
//! chi^2 with 2 degrees of freedom at p = 0.001
constexpr double kCurvatureChi2 = 13.8;

/** The coarse stage's last step is below kCoarseEps: the solution is within a few hundredths of a
pixel of the optimum over the fine pixels (sd). One Gauss–Newton step there through the driver
(LMSettings::evaluateSteps false: taken on the linearised model, without evaluating the model again,
as cv::cornerSubPix takes its last step, when it is below kFinalStep and its bounds hold:
CornerProblem with finalStep); the cost is the linearised one. The normal equations at the start tell
whether the window shows uneven light (testLight: lightPlanes). False when the step is not taken. */
bool ModelFit::finalStep(bool testLight)
{
    CornerModel f0;
    if (!f0.set(s.params.model, fs.p, s.params.tanhRho, shape)) return false;
    accumulate(f0, quad, sd, fs.ne, false, testLight || (fs.free & FREE_PLANES));
    if (testLight)
    {
        // with correlated noise the planes' score has the variance of the noise's low-frequency
        // density s (their columns are smooth), not the pixels' variance c_0: the test in units of s
        NoiseLags noise;
        const double lowFrequency = s.correlatedNoise && noiseLags(f0, quad, sd, w, fs.ne, fs.free | FREE_PLANES, true, noise) &&
                                    noise.s > 0 ? noise.s / noise.c[0] : 1.0;
        fs.free = lightPlanes(fs.ne, fs.free, lowFrequency);
    }
    const CornerProblem pb = problem(fs.free, true);
    CornerProblem::State x;
    std::copy(fs.p, fs.p + NPARAMS, x.p);
    LMSettings lm;
    lm.maxIters = 1; lm.eps = kFinalStep; lm.mu = 1e-9; lm.evaluateSteps = false; lm.startEvaluated = true;
    if (!levenbergMarquardt(pb, x, fs.ne, lm).linearStep) return false;
    std::copy(x.p, x.p + NPARAMS, fs.p);
    return true;
}

//! curved edges from the straight solution (CornerModelParams::curvedEdges), kept when the two
//! curvatures lower the cost significantly (kCurvatureChi2)
void ModelFit::curvatureTest(int maxIters)
{
    double pc[NPARAMS];
    std::copy(fs.p, fs.p + NPARAMS, pc);
    Normal nc;
    const Stage cs = stage(maxIters, s.eps, pc, nc, fs.free | FREE_CURVED);
    fs.iterations += cs.iterations;
    const double var = fs.ne.variance(freeCount(fs.free | FREE_CURVED));
    if ((cs.status == CORNER_CONVERGED || cs.status == CORNER_MAX_ITER) && fs.ne.cost - nc.cost > kCurvatureChi2 * var)
    {
        std::copy(pc, pc + NPARAMS, fs.p);
        fs.ne = nc; fs.status = cs.status; fs.free |= FREE_CURVED;
    }
}

//! the fit's result: its status, the canonical parameters and the position covariance
void ModelFit::result(CornerFit& out) const
{
    const int nFit = sd.n;
    const double* p = fs.p;
    const Normal& ne = fs.ne;
    const int status = fs.status;
    const unsigned free = fs.free;
    if (status == CORNER_DEGENERATE || !CornerModel::admissible(p))
    {
        out.status = CORNER_DEGENERATE;
        return;
    }

    const int N = nFit;
    out.cost = ne.cost;
    const double sigma2 = ne.variance(freeCount(free));
    if (status == CORNER_DIVERGED)
    {
        out.status = status;
        return;
    }
    // (the edges' cos(alpha - beta), as CornerModel::set has it)
    const double rho = std::cos(p[P_ALPHA]) * std::cos(p[P_BETA]) + std::sin(p[P_ALPHA]) * std::sin(p[P_BETA]);
    if (std::abs(rho) > kMaxEdgeCos)
    {
        out.status = CORNER_DEGENERATE;
        return;
    }
    // the gain and offset at the corner (the planes are in window coordinates)
    const double gain0 = p[P_GAIN] + p[P_GAIN_U] * p[P_X] + p[P_GAIN_V] * p[P_Y];
    const double offset0 = p[P_OFFSET] + p[P_OFFSET_U] * p[P_X] + p[P_OFFSET_V] * p[P_Y];
    if (std::abs(gain0) < s.minContrast || std::abs(gain0) < s.params.minSNR * std::sqrt(sigma2))
    {
        // the model check tells a low contrast (the residual is the window's noise) from a misfit
        out.status = CORNER_LOW_CONTRAST;
        out.rmse = std::sqrt(ne.rss / std::max(1, N));
        out.gain = gain0;
        out.pixels = N;
        return;
    }
    Matx22d cov;
    if (!positionCovariance(ne.A, free, sigma2, cov))
    {
        out.status = CORNER_DEGENERATE;
        return;
    }
    double alpha = p[P_ALPHA], beta = p[P_BETA], lambda = gain0, ca = p[P_CURV_A], cb = p[P_CURV_B];
    canonicalForm(shape, alpha, beta, lambda, ca, cb);
    const double gainSign = lambda * gain0 < 0 ? -1.0 : 1.0;  // the gain plane turns with the gain
    out.status = (status == CORNER_CONVERGED && w.clipped) ? CORNER_CLIPPED : status;
    out.x = p[P_X]; out.y = p[P_Y];
    out.rmse = std::sqrt(ne.rss / std::max(1, N));
    out.sigma = p[P_SIGMA];
    out.alpha = alpha; out.beta = beta;
    out.gain = lambda; out.offset = offset0;
    out.offsetU = p[P_OFFSET_U]; out.offsetV = p[P_OFFSET_V];
    out.gainU = gainSign * p[P_GAIN_U]; out.gainV = gainSign * p[P_GAIN_V];
    out.curvA = ca; out.curvB = cb;
    out.covXX = cov(0, 0); out.covXY = cov(0, 1); out.covYY = cov(1, 1);
    out.pixels = N;
    out.shift = std::sqrt((p[P_X] - offset.x) * (p[P_X] - offset.x) + (p[P_Y] - offset.y) * (p[P_Y] - offset.y));
}

//! ridgeDeviation moves the clipped level in steps of this factor on the step between the fitted
//! levels, up to kRidgeMaxFactor times it and down to the clipping level: an edge seen in the lower
//! tail of its step
constexpr double kRidgeFactor = 1.25;
constexpr double kRidgeMaxFactor = 8.0;
//! ridgeDeviation looks at fits whose clipped level lies beyond the clip by at least this share of
//! the step between the levels: nearer the clip the scan costs time and finds nothing
//! (ablation.md row kRidgeMinExcess)
SUBPIX_THRESHOLD(double, kRidgeMinExcess, 0.25);
//! the fits within this many residual variances of the fit's cost bound its position's deviation
//! (the 4-sigma region of a chi^2 with one degree of freedom)
constexpr double kRidgeMaxChi2 = 16.0;

/** A censored fit whose clipped level lies beyond the clipping level by kRidgeMinExcess of the step or
more has seen the edges to the clipped side only in the lower part of their step: lower steps with
sharper edges, or higher ones with wider, explain the pixels nearly as well, and the corner moves with
them (a ridge of gain, blur and position that the covariance at the minimum does not show: markers on
grounds of 2.4-10x the clip, 0.6-2.5 px off, their deviation 0.2-0.5 px, CONVERGED). The profile
likelihood along it: the fit again with the step between the levels held at kRidgeFactor^k times its
value (the level of the visible side held, the rest free, each from the one before), up and down while
within kRidgeMaxChi2 residual variances of the fit's cost; each fit j, Delta_j variances above it with
its corner moved by d_j, makes the position's deviation along d_j at least |d_j| / sqrt(max(Delta_j, 1)). */
void ModelFit::ridgeDeviation(int maxIters, CornerFit& out)
{
    if (w.clippedSide() == 0) return;  // (none, or both sides)
    const bool upper = w.clippedSide() > 0;
    const double* p = fs.p;
    const double step = 2 * std::abs(p[P_GAIN]);  // (at the window centre, as the levels are set)
    const double low = p[P_OFFSET] - 0.5 * step, high = p[P_OFFSET] + 0.5 * step;
    if (upper ? !(high - w.censorHigh > kRidgeMinExcess * step) : !(w.censorLow - low > kRidgeMinExcess * step)) return;
    const double var = fs.ne.variance(freeCount(fs.free));
    if (!(var > 0)) return;
    Matx22d C(out.covXX, out.covXY, out.covXY, out.covYY);
    for (double factor : {kRidgeFactor, 1.0 / kRidgeFactor})
    {
        double q[NPARAMS];
        std::copy(p, p + NPARAMS, q);
        for (double f = factor; f <= kRidgeMaxFactor && f >= 1.0 / kRidgeMaxFactor; f *= factor)
        {
            // the step f times the fit's, from the last fit's visible level
            const double g = f * p[P_GAIN], half = std::abs(q[P_GAIN]);
            const double visible = upper ? q[P_OFFSET] - half : q[P_OFFSET] + half;
            const double level = upper ? visible + 2 * std::abs(g) : visible - 2 * std::abs(g);
            if (upper ? level <= w.censorHigh : level >= w.censorLow) break;  // (no longer beyond the clip)
            q[P_GAIN_U] *= g / q[P_GAIN]; q[P_GAIN_V] *= g / q[P_GAIN];
            q[P_GAIN] = g;
            q[P_OFFSET] = 0.5 * (visible + level);
            Normal ne;
            const Stage st = stage(maxIters, s.eps, q, ne, fs.free & ~(1u << P_GAIN));
            out.iterations += st.iterations;
            const double delta = (ne.cost - fs.ne.cost) / var;
            if ((st.status != CORNER_CONVERGED && st.status != CORNER_MAX_ITER) || !(delta <= kRidgeMaxChi2)) break;
            const Vec2d d(q[P_X] - p[P_X], q[P_Y] - p[P_Y]);
            const double len = std::sqrt(d.dot(d));
            if (!(len > 0)) continue;
            // the deviation along d at least the profile's: C += (s^2 - u^T C u) u u^T
            const Vec2d u = d * (1.0 / len);
            const double s2 = len * len / std::max(delta, 1.0), cur = u.dot(C * u);
            if (s2 > cur) C += (s2 - cur) * (u * u.t());
        }
    }
    out.covXX = C(0, 0); out.covXY = 0.5 * (C(0, 1) + C(1, 0)); out.covYY = C(1, 1);
}

/** The schedule: a coarse stage on a quarter of the pixels (every other row and column) until the
corner moves by less than kCoarseEps, or the steps shrink fast enough that the move they leave is
(the rate test, LMSettings::rateTest); then the final
step on all pixels (those beyond CornerModel::kTail sigmas of both edges enter the normal equations
as the ideal step), or the Levenberg–Marquardt iterations on them when that step is too large. Small
windows (a coarse grid below kCoarseGridPixels) run that stage on all pixels: its last step, whose
move with those it leaves is below eps, is the final step (taken without evaluating the model
again). Then the optional curvature test and the result. */
void ModelFit::run(const double* p0, CornerFit& out)
{
    out = CornerFit();
    out.type = shape;
    std::copy(p0, p0 + NPARAMS, fs.p);
    const bool sparse = (size_t)w.fitPixels(true).n >= kCoarseGridPixels;
    // the illumination planes: free throughout (CORNER_LIGHT_PLANES), or freed by the score test
    // at the final step of large windows (CORNER_LIGHT_AUTO; see lightPlanes)
    fs.free = s.params.illumination == CORNER_LIGHT_PLANES ? (unsigned)(FREE_STRAIGHT | FREE_PLANES) : (unsigned)FREE_STRAIGHT;
    // (not in a lens-straightened frame: its pixels are not a uniform grid and the image's blur
    // varies across it, which the planes' columns partly take up: thresholds.md)
    const bool testLight = s.params.illumination == CORNER_LIGHT_AUTO && sparse && !w.straight;
    Stage coarse, fine;
    if (s.maxIters > 1 || !sparse)
    {
        sd.select(w, sparse);
        if (sd.coarse) fs.p[P_SIGMA] = std::max(fs.p[P_SIGMA], kCoarseMinSigma);  // (the grid's blur range: CornerProblem::minSigma)
        coarse = stage(sparse ? s.maxIters - 1 : s.maxIters, std::max(s.eps, kCoarseEps), fs.p, fs.ne, fs.free, true);
        if (coarse.status == CORNER_DIVERGED || coarse.status == CORNER_DEGENERATE)
        {
            out.status = coarse.status; out.iterations = coarse.iterations;
            return;
        }
    }
    const int fineIters = std::max(1, s.maxIters - std::max(0, coarse.iterations - 1));
    sd.select(w, false);
    if (!sparse) { fine = coarse; coarse = Stage(); }
    else if (coarse.status == CORNER_CONVERGED && finalStep(testLight))
    {
        fine.status = CORNER_CONVERGED;
        fine.iterations = 1;
    }
    else
        fine = stage(fineIters, s.eps, fs.p, fs.ne, fs.free);
    fs.status = fine.status;
    fs.iterations = coarse.iterations + fine.iterations;
    if (s.params.curvedEdges && fs.status != CORNER_DIVERGED && fs.status != CORNER_DEGENERATE)
        curvatureTest(fineIters);
    out.iterations = fs.iterations;
    result(out);
    if (out.status < CORNER_FAILED && sd.x.n > 0) ridgeDeviation(fineIters, out);
    out.repXX = out.covXX; out.repXY = out.covXY; out.repYY = out.covYY;
    // with correlated noise (CornerModelParams::correlatedNoise) the sandwich of the noise's
    // autocovariance, where it is a covariance (a negative correlation's terms may exceed the white one)
    CornerModel f;
    NoiseLags noise;
    if (out.status < CORNER_FAILED && s.correlatedNoise && f.set(s.params.model, fs.p, s.params.tanhRho, shape) &&
        noiseLags(f, quad, sd, w, fs.ne, fs.free, false, noise))
    {
        // (the white part sigma^2 S_0 replaced: cov keeps the censored pixels' information)
        const Matx22d C = Matx22d(out.covXX, out.covXY, out.covXY, out.covYY) + noise.positionCovariance() -
                          fs.ne.variance(freeCount(fs.free)) * noise.S[0];
        if (C(0, 0) > 0 && C(1, 1) > 0 && C(0, 0) * C(1, 1) - C(0, 1) * C(0, 1) > 0) { out.repXX = C(0, 0); out.repXY = C(0, 1); out.repYY = C(1, 1); }
    }
}

void fitModel(const WindowData& w, Point2d offset, const FitSettings& s, int shape, const double* p0, CornerFit& out,
              StageData& sd)
{
    ModelFit(w, offset, s, shape, sd).run(p0, out);
}

}} // namespace cv::subpix
