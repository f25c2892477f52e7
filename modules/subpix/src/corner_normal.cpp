// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The normal equations of the corner model over a stage's pixels: the model kernel's (pixel
// centres or the pixel quadrature) and the censored pixels' terms of the Tobit likelihood.
#include "precomp.hpp"
#include "corner_stage.hpp"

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
    const KernelScratch scratch = sd.ws.get(n, true);
    float qx[16], qy[16], qw[16];
    const int nq = quadPoints(quad, qx, qy, qw);
    sd.C.resize(std::max(sd.C.size(), (size_t)n));
    float* dC[NGEOM];
    for (int i = 0; i < NGEOM; i++) { sd.dC[i].resize(sd.C.size()); dC[i] = sd.dC[i].data(); }
    modelKernel().pixelAverage(f, x.u, x.v, n, qx, qy, qw, nq, sd.C.data(), dC, scratch);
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
    const KernelScratch scratch = sd.ws.get(n, quad.weights.size() > 1);
    if (quad.weights.size() == 1)
        kernel.normalEquations(f, sd.u, sd.v, sd.val, n, ng, planes, sums, scratch);
    else
    {
        // area average of C_f over each pixel: weighted sum over the quadrature points
        float qx[16], qy[16], qw[16];
        const int nq = quadPoints(quad, qx, qy, qw);
        sd.C.resize(n);
        float* dC[NGEOM];
        for (int i = 0; i < NGEOM; i++) { sd.dC[i].resize(n); dC[i] = sd.dC[i].data(); }
        kernel.pixelAverage(f, sd.u, sd.v, n, qx, qy, qw, nq, sd.C.data(), dC, scratch);
        kernel.normalFromColumns(f, sd.u, sd.v, sd.C.data(), dC, sd.val, n, ng, planes, sums);
    }
    ne.A = Eigen::Map<const Eigen::Matrix<double, NPARAMS, NPARAMS, Eigen::RowMajor> >(&sums.A[0][0]);
    ne.g = Eigen::Map<const VecP>(sums.g);
    ne.cost = ne.rss = sums.cost;
    ne.n = n;
    if (sd.x.n > 0) accumulateCensored(f, quad, sd, ne, ng, planes);
}

}} // namespace cv::subpix
