// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The normal equations of the corner model over a stage's pixels: the model kernel's (pixel
// centres or the pixel quadrature) and the censored pixels' terms of the Tobit likelihood.
#include "precomp.hpp"
#include "corner_stage.hpp"
#include "levenberg_marquardt.hpp"

namespace cv { namespace subpix {

namespace {

//! the quadrature's points and weights as the kernels take them (at most 16); their count
inline int quadPoints(const PixelQuadrature& quad, float* qx, float* qy, float* qw)
{
    const int nq = (int)std::min(quad.weights.size(), (size_t)16);
    for (int q = 0; q < nq; q++)
    {
        qx[q] = (float)quad.offsets[q].x; qy[q] = (float)quad.offsets[q].y; qw[q] = (float)quad.weights[q];
    }
    return nq;
}

//! the average of C_f and its derivatives over each of the n pixels (u, v): sd.C, and dC[j] = sd.dC[j]
//! (the kernel's pixelAverage over the quadrature's points)
void pixelAverages(const CornerModel& f, const PixelQuadrature& quad, StageData& sd, const float* u, const float* v, int n,
                   float** dC)
{
    const KernelScratch scratch = sd.ws.get(n, true);
    float qx[16], qy[16], qw[16];
    const int nq = quadPoints(quad, qx, qy, qw);
    sd.C.resize(std::max(sd.C.size(), (size_t)n));
    for (int i = 0; i < NGEOM; i++) { sd.dC[i].resize(sd.C.size()); dC[i] = sd.dC[i].data(); }
    modelKernel().pixelAverage(f, u, v, n, qx, qy, qw, nq, sd.C.data(), dC, scratch);
}

/** Adds the censored pixels' terms to ne (a Tobit likelihood, Tobin 1958). A pixel at the upper
clipping level observes only that the gray level mu + noise is above it: likelihood Phi(t),
t = (mu - high) / s (at the lower level t = (low - mu) / s), s the noise sigma. In the units of the
cost (sum r^2 = -2 s^2 log-likelihood + const) its term is -2 s^2 log Phi(t); its gradient is that
of a residual r = -+ s m(t) (m = phi / Phi: the expected excess of the true gray level over the
level), its Gauss–Newton weight the curvature m (m + t), in (0, 1). The fit is then the
maximum-likelihood one of clipped data: far beyond the level a pixel adds nothing, a model on the
wrong side of it a residual to the level. Columns as the kernel's: (Lambda dC, C, 1, u, v, u C, v C). */
void accumulateCensored(const CornerModel& f, const PixelQuadrature& quad, StageData& sd, Normal& ne, int ng, bool planes)
{
    const CensoredSet& x = sd.x;
    const int n = x.n;
    float* dC[NGEOM];
    pixelAverages(f, quad, sd, x.u, x.v, n, dC);
    const double* p = f.p;
    const double s = x.noise;
    int cols[NPARAMS], m = 0;  // the parameters the columns belong to
    for (int a = 0; a < ng; a++) cols[m++] = a;
    for (int l = P_GAIN; l < (planes ? (int)NPARAMS : (int)P_OFFSET_U); l++) cols[m++] = l;
    for (int i = 0; i < n; i++)
    {
        const double u = x.u[i], v = x.v[i], C = sd.C[i];
        const double Lambda = p[P_GAIN] + p[P_GAIN_U] * u + p[P_GAIN_V] * v;
        const double mu = p[P_OFFSET] + p[P_OFFSET_U] * u + p[P_OFFSET_V] * v + Lambda * C;
        const bool upper = x.side[i] > 0;
        const double t = upper ? (mu - x.high) / s : (x.low - mu) / s;
        double logPhi, mills;
        logPhiMills(t, logPhi, mills);
        const double r = upper ? -s * mills : s * mills;
        const double wt = std::min(std::max(mills * (mills + t), 0.0), 1.0);
        double J[NPARAMS];
        int k = 0;
        for (int a = 0; a < ng; a++) J[k++] = Lambda * dC[a][i];
        J[k++] = C; J[k++] = 1;
        if (planes) { J[k++] = u; J[k++] = v; J[k++] = u * C; J[k++] = v * C; }
        for (int a = 0; a < m; a++)
        {
            ne.g[cols[a]] += r * J[a];
            for (int b = 0; b < m; b++) ne.A(cols[a], cols[b]) += wt * J[a] * J[b];
        }
        ne.cost -= 2 * s * s * logPhi;
    }
}

} // namespace

/** normal equations of the model at f over the stage's pixels (the kernel chosen for this CPU):
the curvature columns when curved, those of the illumination planes when planes */
void accumulate(const CornerModel& f, const PixelQuadrature& quad, StageData& sd, Normal& ne, bool curved, bool planes)
{
    const ModelKernel& kernel = modelKernel();
    const int n = sd.n;
    // with straight edges the curvature columns are not needed (those parameters are held at 0)
    const int ng = curved ? (int)NGEOM : (int)P_CURV_A;
    NormalSums sums;
    if (quad.weights.size() == 1)
        kernel.normalEquations(f, sd.u, sd.v, sd.val, n, ng, planes, sums, sd.ws.get(n));
    else
    {
        // area average of C_f over each pixel: weighted sum over the quadrature points
        float* dC[NGEOM];
        pixelAverages(f, quad, sd, sd.u, sd.v, n, dC);
        kernel.normalFromColumns(f, sd.u, sd.v, sd.C.data(), dC, sd.val, n, ng, planes, sums);
    }
    ne.A = Eigen::Map<const Eigen::Matrix<double, NPARAMS, NPARAMS, Eigen::RowMajor> >(&sums.A[0][0]);
    ne.g = Eigen::Map<const VecP>(sums.g);
    ne.cost = ne.rss = sums.cost;
    ne.n = n;
    if (sd.x.n > 0) accumulateCensored(f, quad, sd, ne, ng, planes);
}

//! the lags (dx, dy) of correlatedNoiseCovariance: half of those within kNoiseLag px on the grid
//! (dy > 0, or dy = 0 and dx > 0; the others are their opposites): 12, demosaicing's reach
constexpr int kNoiseLag = 2;
//! the residual's autocorrelation is the noise's when its Box–Pierce statistic sum n_l rho_l^2
//! exceeds chi^2 with 12 degrees of freedom at p = 0.01 (else the noise is white: no term)
constexpr double kCorrelationChi2 = 26.22;

bool correlatedNoiseCovariance(const CornerModel& f, const PixelQuadrature& quad, StageData& sd, const WindowData& w,
                               const Normal& ne, unsigned free, Matx22d& extra)
{
    extra = Matx22d::zeros();
    static thread_local std::vector<int> grid;
    static thread_local std::vector<double> rg, zg;
    const int n = sd.n;
    if (n < 2 || !w.fitGrid(grid) || (int)grid.size() != n) return false;
    const FreeCholesky<NPARAMS> chol(ne.A, free);
    if (!chol.ok) return false;
    // b_x, b_y: the position's rows of A^-1; pixel i's residual r_i moves the position by -z_i r_i,
    // z_i = (b_x . J_i, b_y . J_i)
    const VecP bx = chol.solve(VecP::Unit(P_X)), by = chol.solve(VecP::Unit(P_Y));
    // the model's pixel averages and Jacobian at f, the residuals r = model - data on the window's grid
    float* dC[NGEOM];
    pixelAverages(f, quad, sd, sd.u, sd.v, n, dC);
    const int W = 2 * w.halfW + 1, H = 2 * w.halfH + 1;
    rg.assign((size_t)W * H, std::numeric_limits<double>::quiet_NaN());
    zg.assign((size_t)2 * W * H, 0.0);
    double r2 = 0;
    for (int i = 0; i < n; i++)
    {
        double J[NPARAMS], dCi[NGEOM];
        for (int a = 0; a < NGEOM; a++) dCi[a] = dC[a][i];
        const double r = modelFromAverage(f.p, sd.u[i], sd.v[i], sd.C[i], dCi, J) - sd.val[i];
        double zx = 0, zy = 0;
        for (int k = 0; k < NPARAMS; k++) { zx += bx[k] * J[k]; zy += by[k] * J[k]; }
        rg[grid[i]] = r;
        zg[2 * grid[i]] = zx; zg[2 * grid[i] + 1] = zy;
        r2 += r * r;
    }
    const double R0 = r2 / n;
    if (!(R0 > 0)) return false;
    // per lag l: the residual's autocovariance R_l over the pixel pairs at that lag, and the pairs'
    // sum S_l + S_l^T of z_a z_b^T; the covariance's term sum_l R_l (S_l + S_l^T)
    double q = 0;
    for (int dy = 0; dy <= kNoiseLag; dy++)
        for (int dx = dy == 0 ? 1 : -kNoiseLag; dx <= kNoiseLag; dx++)
        {
            double rr = 0, sxx = 0, sxy = 0, syy = 0;
            int pairs = 0;
            for (int y = 0; y + dy < H; y++)
                for (int x = std::max(0, -dx); x < W && x + dx < W; x++)
                {
                    const int a = y * W + x, b = (y + dy) * W + x + dx;
                    if (std::isnan(rg[a]) || std::isnan(rg[b])) continue;
                    rr += rg[a] * rg[b];
                    sxx += 2 * zg[2 * a] * zg[2 * b];
                    sxy += zg[2 * a] * zg[2 * b + 1] + zg[2 * a + 1] * zg[2 * b];
                    syy += 2 * zg[2 * a + 1] * zg[2 * b + 1];
                    pairs++;
                }
            if (pairs == 0) continue;
            const double R = rr / pairs;
            q += pairs * (R / R0) * (R / R0);
            extra += Matx22d(R * sxx, R * sxy, R * sxy, R * syy);
        }
    return q > kCorrelationChi2;
}

}} // namespace cv::subpix
