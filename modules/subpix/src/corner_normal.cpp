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

Matx22d NoiseLags::positionCovariance() const
{
    Matx22d C = Matx22d::zeros();
    for (int l = 0; l < kNoiseLags; l++) C += c[l] * S[l];
    // in no direction is the noise's density taken below one standard deviation of its own estimate
    // (sqrt(v) c_0): an estimate within its noise of zero would report the position known to a
    // fraction of its error. With S_0 = L L^T, the eigenvalues of L^-1 C L^-T floored at that
    const double a = std::sqrt(S[0](0, 0));
    if (!(a > 0)) return Matx22d::zeros();
    const double b = S[0](1, 0) / a, d2 = S[0](1, 1) - b * b;
    if (!(d2 > 0)) return Matx22d::zeros();
    const Matx22d L(a, 0, b, std::sqrt(d2)), Li = L.inv();
    Matx22d M = Li * C * Li.t(), V;
    Vec2d e;
    eigen(M, e, V);  // (rows of V: the eigenvectors)
    const double low = std::sqrt(sampling) * c[0];
    M = V.t() * Matx22d(std::max(e[0], low), 0, 0, std::max(e[1], low)) * V;
    return (1 + sampling) * (L * M * L.t());
}

bool noiseLags(const CornerModel& f, const PixelQuadrature& quad, StageData& sd, const WindowData& w, const Normal& ne,
               unsigned free, bool linearised, NoiseLags& out)
{
    typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> MatR;
    static thread_local std::vector<int> gridBuf, cellBuf;
    static thread_local MatR jBuf, yBuf;
    static thread_local Eigen::VectorXd rBuf;
    static thread_local std::vector<double> bufs;
    std::vector<int>& grid = gridBuf;  // (one look-up of the thread's buffers)
    std::vector<double>& buf = bufs;
    const int n = sd.n;
    if (n < 2 || !w.fitGrid(grid) || (int)grid.size() != n) return false;
    const FreeCholesky<NPARAMS> chol(ne.A, free);
    if (!chol.ok || chol.n < 2 || chol.idx[0] != P_X || chol.idx[1] != P_Y) return false;
    const int k = chol.n;
    // the window's grid padded by kNoiseLag cells, so that the pixel at lag (dx, dy) of cell a is
    // cell a + dy Wp + dx; the half-plane's lags after lag 0, and each one's ring (its max norm; 0
    // for a lag of its own, within kNoiseLagOwn)
    const int W = 2 * w.halfW + 1, H = 2 * w.halfH + 1, Wp = W + 2 * kNoiseLag, Np = Wp * (H + 2 * kNoiseLag);
    int lagOffset[kNoiseLags] = {0}, ring[kNoiseLags] = {0}, nl = 1;
    for (int dy = 0; dy <= kNoiseLag; dy++)
        for (int dx = dy == 0 ? 1 : -kNoiseLag; dx <= kNoiseLag; dx++)
        {
            const int m = std::max(std::abs(dx), dy);
            ring[nl] = m > kNoiseLagOwn ? m : 0;
            lagOffset[nl++] = dy * Wp + dx;
        }
    // per cell of that grid, in columns of Np (0 off the fit's pixels): the fit's pixels (mask 1),
    // the residual r = model - data at f (first in r, the fit's pixels in order), and below the
    // position's influence z and Y; the model's pixel averages and Jacobian J on the free parameters
    float* dC[NGEOM];
    pixelAverages(f, quad, sd, sd.u, sd.v, n, dC);
    MatR& Jf = jBuf;
    Jf.resize(n, k);
    enum { C_MASK, C_R, C_ZX, C_ZY, C_Y };
    buf.assign((size_t)Np * (C_Y + k), 0.0);
    auto column = [&](int c) { return &buf[(size_t)c * Np]; };
    std::vector<int>& cell = cellBuf;
    cell.resize(n);
    // next to a censored level the pixels that read are a truncated sample (their residual leans away
    // from the level, alike at every lag): the moments leave out the pixels whose model lies within
    // kTruncationSigmas of the noise from a censored level (unless fewer than a quarter would be left)
    const double reach = w.censored ? kTruncationSigmas * w.censorNoise : 0.0;
    const double truncatedLow = w.censored ? w.censorLow + reach : -HUGE_VAL, truncatedHigh = w.censored ? w.censorHigh - reach : HUGE_VAL;
    Eigen::VectorXd& r = rBuf;
    r.resize(n);
    int moments = 0;
    for (int i = 0; i < n; i++)
    {
        double J[NPARAMS], dCi[NGEOM];
        for (int a = 0; a < NGEOM; a++) dCi[a] = dC[a][i];
        const double model = modelFromAverage(f.p, sd.u[i], sd.v[i], sd.C[i], dCi, J);
        r[i] = model - sd.val[i];
        for (int j = 0; j < k; j++) Jf(i, j) = J[chol.idx[j]];
        const int a = cell[i] = (grid[i] / W + kNoiseLag) * Wp + grid[i] % W + kNoiseLag;
        column(C_MASK)[a] = model > truncatedLow && model < truncatedHigh;
        moments += column(C_MASK)[a] > 0;
    }
    if (moments < n / 4) for (int i = 0; i < n; i++) column(C_MASK)[cell[i]] = 1;
    // Y = J L^-T (A = L L^T: the hat matrix is H = Y Y^T); the position's influence
    // z_a = (b_x . J_a, b_y . J_a) with b_x, b_y the position's rows of A^-1 (pixel a's residual
    // moves the position by -z_a r_a): the first two columns of Y L^-1 (x, y lead the free parameters)
    MatR Linv = MatR::Zero(k, k);
    for (int c = 0; c < k; c++)
    {
        double col[NPARAMS];
        chol.inverseColumn(c, col);
        for (int i = c; i < k; i++) Linv(i, c) = col[i];
    }
    MatR& Y = yBuf;
    Y.noalias() = Jf * Linv.transpose();
    const Eigen::Matrix<double, Eigen::Dynamic, 2> Zf = Y * Linv.leftCols(2);
    // linearised: the residual (I - H) r of the fit with all the free parameters from f
    if (linearised) r -= Y * (Y.transpose() * r);
    // (the pixels left out of the moments are 0 in the columns)
    for (int i = 0; i < n; i++)
    {
        const double m = column(C_MASK)[cell[i]];
        column(C_R)[cell[i]] = m * r[i];
        column(C_ZX)[cell[i]] = Zf(i, 0); column(C_ZY)[cell[i]] = Zf(i, 1);
        for (int j = 0; j < k; j++) column(C_Y + j)[cell[i]] = m * Y(i, j);
    }
    // per lag l, E_l the symmetric indicator of the fit's pixel pairs at +-l (E_0 = I):
    //   q_l = r^T E_l r, D_l = tr(E_l E_l) (the pairs, twice), h_l = tr(E_l H), S_l = Z^T E_l Z
    double q[kNoiseLags], D[kNoiseLags], h[kNoiseLags];
    Matx22d* S = out.S;
    for (int l = 0; l < nl; l++)
    {
        const int o = lagOffset[l], len = Np - o;
        // sum_a u_a v_{a + o}: the pairs at lag l (zero-padded, so no pair leaves the grid)
        auto lagSum = [&](int cu, int cv) {
            return Eigen::Map<const Eigen::VectorXd>(column(cu), len).dot(Eigen::Map<const Eigen::VectorXd>(column(cv) + o, len));
        };
        const double both = l == 0 ? 1.0 : 2.0;  // (a pair at +-l counts twice in E_l)
        q[l] = both * lagSum(C_R, C_R);
        D[l] = both * lagSum(C_MASK, C_MASK);
        h[l] = 0;
        for (int j = 0; j < k; j++) h[l] += both * lagSum(C_Y + j, C_Y + j);
        const double xx = lagSum(C_ZX, C_ZX), yy = lagSum(C_ZY, C_ZY), xy = lagSum(C_ZX, C_ZY), yx = lagSum(C_ZY, C_ZX);
        S[l] = l == 0 ? Matx22d(xx, xy, xy, yy) : Matx22d(2 * xx, xy + yx, xy + yx, 2 * yy);
    }
    if (!(q[0] > 0) || !(D[0] > 0)) return false;
    // the noise's covariance sum_l c_l E_l from the residual r = (I - H) noise:
    //   E[q_l] = tr(E_l (I - H) C (I - H)) ~= D_l c_l - h_l s,  s = c_0 + 2 sum_{l>0} c_l,
    // with H C ~= C H ~= s H (H even over the noise's reach); a plain autocorrelation of r would
    // count the fit's projection as a negative correlation along the edges. s from the lags of
    // their own (fed the rings' too, the approximation's error at their reach biases all the
    // others: thresholds.md), in closed form:
    //   c_l = (q_l + h_l s) / D_l,  s = alpha / (1 - beta),  alpha = sum w_l q_l / D_l,  beta = sum w_l h_l / D_l
    double alpha = 0, beta = 0;
    for (int l = 0; l < nl; l++)
        if (ring[l] == 0 && D[l] > 0)
        {
            const double wl = l == 0 ? 1.0 : 2.0;
            alpha += wl * q[l] / D[l]; beta += wl * h[l] / D[l];
        }
    if (!(beta < 0.5)) return false;  // (the model takes most of the window's degrees of freedom)
    out.s = alpha / (1 - beta);
    // a ring's covariance from its pairs pooled: c_m = (sum q_l + s sum h_l) / sum D_l over its lags
    double qRing[kNoiseLag + 1] = {0}, dRing[kNoiseLag + 1] = {0}, hRing[kNoiseLag + 1] = {0};
    for (int l = 0; l < nl; l++)
        if (ring[l] > 0) { qRing[ring[l]] += q[l]; dRing[ring[l]] += D[l]; hRing[ring[l]] += h[l]; }
    for (int l = 0; l < nl; l++)
    {
        const int m = ring[l];
        const double ql = m ? qRing[m] : q[l], dl = m ? dRing[m] : D[l], hl = m ? hRing[m] : h[l];
        out.c[l] = dl > 0 ? (ql + hl * out.s) / dl : 0.0;
    }
    // the estimate's relative sampling variance for white noise, of the position's noise density
    // t = tr(S_0^-1 sum_l c_l S_l) / 2 = sum_l tau_l c_l (tau_l = tr(S_0^-1 S_l) / 2): over the D_l / 2
    // pairs var(c_l) = 2 c_0^2 / D_l (a ring's pooled, with the sum of its lags' tau), so
    // var(t) / c_0^2 = sum_l tau_l^2 2 / D_l
    const double det0 = S[0](0, 0) * S[0](1, 1) - S[0](0, 1) * S[0](1, 0);
    if (!(det0 > 0)) return false;
    const Matx22d S0inv = S[0].inv();
    double tauRing[kNoiseLag + 1] = {0};
    out.sampling = 2 / D[0];
    for (int l = 1; l < nl; l++)
    {
        const double tau = 0.5 * trace(S0inv * S[l]);
        if (ring[l] > 0) tauRing[ring[l]] += tau;
        else if (D[l] > 0) out.sampling += tau * tau * 2 / D[l];
    }
    for (int m = kNoiseLagOwn + 1; m <= kNoiseLag; m++)
        if (dRing[m] > 0) out.sampling += tauRing[m] * tauRing[m] * 2 / dRing[m];
    return std::isfinite(out.s) && out.c[0] > 0;
}

}} // namespace cv::subpix
