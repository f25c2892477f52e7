// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Implementation of the ModelKernel (model_kernel.hpp) for one instruction set: included by
// model_kernel*.cpp with SUBPIX_SIMD_NS set to that instruction set's namespace. The code here uses
// the formulas of corner_model.hpp only as templates instantiated on this namespace's FloatChunk,
// the CornerModel only through its data members, and plain loops: every function compiled with
// this instruction set is in its namespace, none is a copy of an inline function the linker could
// share with baseline code (checked on the AVX2 object: ctest subpix_kernel_symbols, src/README.md).
#include "float_chunk.hpp"
#include "model_kernel.hpp"

namespace cv { namespace subpix { namespace SUBPIX_SIMD_NS {

//! one blurred edge (the exact model near one edge only): the one each point is near (nearH: the
//! edge alpha, else beta), signed by the side of the other
SUBPIX_CHUNK_INLINE void edgeChunk(const FloatChunk& h, const FloatChunk& k, const ChunkMask& nearH, FloatChunk& C,
                                   FloatChunk& Ch, FloatChunk& Ck, FloatChunk& Cr)
{
    const FloatChunk zero = FloatChunk::Zero();
    const FloatChunk x = nearH.select(h, k);
    const FloatChunk s = nearH.select(k, h).sign();
    FloatChunk Ce, De;
    edgeTerm(x, Ce, De);
    C = s * Ce;
    Ch = nearH.select(s * De, zero);
    Ck = nearH.select(zero, s * De);
    Cr = zero;
}

//! the model at one chunk of points (du, dv relative to the corner) of one tier (exact model:
//! 1 = near one edge, 2 = near the apex; the tanh model has no tiers)
SUBPIX_CHUNK_INLINE void evalChunk(const CornerModel& f, int tier, const FloatChunk& du, const FloatChunk& dv,
                                   FloatChunk& C, FloatChunk* d)
{
    if (f.model == CORNER_MODEL_TANH)
    {
        C = tanhTerm(f, du, dv, d);
        return;
    }
    const float sa = (float)f.sa, ca = (float)f.ca, sb = (float)f.sb, cb = (float)f.cb, is = (float)f.invSigma;
    const float qa = (float)f.p[P_CURV_A], qb = (float)f.p[P_CURV_B];
    const FloatChunk h = edgeDistance(du, dv, sa, ca, qa) * is, k = edgeDistance(du, dv, sb, cb, qb) * is;
    FloatChunk Ch, Ck, Cr;
    if (tier == 1)
        edgeChunk(h, k, h.abs() < (float)CornerModel::kTail, C, Ch, Ck, Cr);
    else
        apexTerm(f, h, k, C, Ch, Ck, Cr);
    chainRule(f, du, dv, h, k, Ch, Ck, Cr, d);
}

SUBPIX_CHUNK_INLINE int imin(int a, int b) { return a < b ? a : b; }

//! a distance (sigmas) from an edge whose blur is below float precision: phi(10) = 8e-23
constexpr float kStepDistance = 10.f;

/** The model at one chunk of points taken as they come (the window's pixels in order): each lane by
the formula of the chunk's nearest tier (the apex formula holds everywhere, the edge formula where
no point is near the apex), the lanes far from both edges the step (C = +-1, dC = 0, as the tiers
have it). false when the whole chunk is far from both edges (C set, d not). Curved = false: straight
edges (the curvatures 0), the first five columns of d. */
template<bool Curved = true>
SUBPIX_CHUNK_INLINE bool evalContiguous(const CornerModel& f, const FloatChunk& du, const FloatChunk& dv, FloatChunk& C,
                                        FloatChunk* d)
{
    if (f.model == CORNER_MODEL_TANH)
    {
        C = tanhTerm(f, du, dv, d);
        return true;
    }
    const float sa = (float)f.sa, ca = (float)f.ca, sb = (float)f.sb, cb = (float)f.cb, is = (float)f.invSigma;
    const float qa = (float)f.p[P_CURV_A], qb = (float)f.p[P_CURV_B], T = (float)CornerModel::kTail;
    const FloatChunk h = (Curved ? edgeDistance(du, dv, sa, ca, qa) : du * sa - dv * ca) * is;
    const FloatChunk k = (Curved ? edgeDistance(du, dv, sb, cb, qb) : du * sb - dv * cb) * is;
    const FloatChunk zero = FloatChunk::Zero(), one(1.f), minusOne(-1.f);
    const ChunkMask nearH = h.abs() < T, nearK = k.abs() < T, posH = h > 0.f, posK = k > 0.f;
    // the step far from both edges (a wedge: also far outside either edge, whatever the other)
    ChunkMask far = ~(nearH | nearK);
    FloatChunk step;
    if (f.shape == CORNER_TYPE_L)
    {
        far = far | (h <= -T) | (k <= -T);
        step = (posH & posK).select(one, minusOne);
    }
    else
        step = (posH ^ posK).select(minusOne, one);
    const ChunkMask apex = nearH & nearK & ~far;
    FloatChunk Ch, Ck, Cr;
    if (apex.any())
    {
        // a lane near one edge only takes the other edge as a step, as the tiers do: that distance
        // moved to kStepDistance sigmas, where the apex formula is the one blurred edge's
        const FloatChunk far1(kStepDistance);
        apexTerm(f, nearH.select(h, posH.select(far1, -far1)), nearK.select(k, posK.select(far1, -far1)), C, Ch, Ck, Cr);
    }
    else if ((~far).any())
        edgeChunk(h, k, nearH, C, Ch, Ck, Cr);
    else
    {
        C = step;
        return false;
    }
    C = far.select(step, C);
    Ch = far.select(zero, Ch); Ck = far.select(zero, Ck); Cr = far.select(zero, Cr);
    chainRule<Curved>(f, du, dv, h, k, Ch, Ck, Cr, d);
    return true;
}

//! the lanes' indices (a chunk has at most 32)
static const float kLaneIndex[32] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15,
                                     16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31};

//! 1 in the first cnt lanes, 0 in the padding
SUBPIX_CHUNK_INLINE FloatChunk validLanes(int cnt)
{
    return (loadChunk(kLaneIndex) < (float)cnt).select(FloatChunk(1.f), FloatChunk::Zero());
}

// (the last chunk of a range, out of line: inlined at every load and store of the kernels' loops,
// its lane-by-lane code would double their size, and the kernels of one fit would no longer fit
// the instruction cache together)
static SUBPIX_NOINLINE FloatChunk loadTail(const float* x, int cnt, float x0)
{
    FloatChunk r;
    for (int j = 0; j < kChunk; j++) r[j] = j < cnt ? x[j] - x0 : 0.f;
    return r;
}
static SUBPIX_NOINLINE void storeTail(const FloatChunk& x, float* out, int cnt)
{
    for (int j = 0; j < cnt; j++) out[j] = x[j];
}

//! loads n - i0 (at most a chunk) of the contiguous values x relative to x0, zero-padded
SUBPIX_CHUNK_INLINE FloatChunk loadContiguous(const float* x, int i0, int n, float x0)
{
    if (n - i0 >= kChunk) return loadChunk(x + i0) - x0;
    return loadTail(x + i0, n - i0, x0);
}

/** Splits the points by tier (exact model, X or L): far ones get C = +-1 through onFar(i, s), the others
are listed in s.idx1 (n1 points near one edge) and s.idx2 (n2 near the apex). */
template<typename OnFar>
SUBPIX_CHUNK_INLINE void classify(const CornerModel& f, const float* u, const float* v, int n, unsigned char* tier,
                                  const KernelScratch& sc, int& n1, int& n2, OnFar onFar)
{
    const float x0 = (float)f.p[P_X], y0 = (float)f.p[P_Y];
    const float sa = (float)f.sa, ca = (float)f.ca, sb = (float)f.sb, cb = (float)f.cb, is = (float)f.invSigma;
    const float qa = (float)f.p[P_CURV_A], qb = (float)f.p[P_CURV_B], T = (float)CornerModel::kTail;
    const bool wedge = f.shape == CORNER_TYPE_L;
    n1 = n2 = 0;
    for (int i0 = 0; i0 < n; i0 += kChunk)
    {
        const int cnt = imin(kChunk, n - i0);
        FloatChunk du, dv;
        for (int j = 0; j < kChunk; j++)
        {
            du[j] = j < cnt ? u[i0 + j] - x0 : 0.f;
            dv[j] = j < cnt ? v[i0 + j] - y0 : 0.f;
        }
        // distances to the two edges in sigmas, vectorised; the routing below is scalar
        const FloatChunk h = edgeDistance(du, dv, sa, ca, qa) * is, k = edgeDistance(du, dv, sb, cb, qb) * is;
        for (int j = 0; j < cnt; j++)
        {
            const int i = i0 + j;
            // a wedge (L) is -1 far outside either edge, whatever the other
            const bool outside = wedge && (h[j] <= -T || k[j] <= -T);
            const int t = outside ? 0 : (std::abs(h[j]) < T) + (std::abs(k[j]) < T);
            if (tier) tier[i] = (unsigned char)t;
            if (t == 0) onFar(i, wedge ? (h[j] > 0 && k[j] > 0 ? 1.f : -1.f) : (h[j] > 0) == (k[j] > 0) ? 1.f : -1.f);
            else if (t == 1) sc.idx1[n1++] = i;
            else sc.idx2[n2++] = i;
        }
    }
}

//! loads points idx[i0 .. i0+cnt) (or i0.. when idx is null) relative to the corner, zero-padded
SUBPIX_CHUNK_INLINE void loadPoints(const CornerModel& f, const float* u, const float* v, const int* idx, int i0, int cnt,
                                    FloatChunk& du, FloatChunk& dv)
{
    const float x0 = (float)f.p[P_X], y0 = (float)f.p[P_Y];
    for (int j = 0; j < kChunk; j++)
    {
        const int i = j < cnt ? (idx ? idx[i0 + j] : i0 + j) : -1;
        du[j] = i >= 0 ? u[i] - x0 : 0.f;
        dv[j] = i >= 0 ? v[i] - y0 : 0.f;
    }
}

/** The model at every point: the far ones (exact model) through onFar(i, s), the others chunk by
chunk through onChunk(idx, i0, cnt, C, d, du, dv) with the chunk's points idx[i0 .. i0+cnt) (i0.. when idx
is null), its values C and Jacobian columns d (onChunk may overwrite them). */
template<typename OnFar, typename OnChunk>
SUBPIX_CHUNK_INLINE void forEachChunk(const CornerModel& f, const float* u, const float* v, int n, unsigned char* tiers,
                                      const KernelScratch& sc, OnFar onFar, OnChunk onChunk)
{
    const int* idxs[2] = {0, 0};
    int counts[2] = {n, 0};
    if (f.model == CORNER_MODEL_TANH)
    {
        if (tiers) for (int i = 0; i < n; i++) tiers[i] = 1;
    }
    else
    {
        classify(f, u, v, n, tiers, sc, counts[0], counts[1], onFar);
        idxs[0] = sc.idx1; idxs[1] = sc.idx2;
    }
    FloatChunk du, dv, C, d[NGEOM];
    for (int tier = 1; tier <= 2; tier++)
    {
        const int* idx = idxs[tier - 1];
        const int m = counts[tier - 1];
        for (int i0 = 0; i0 < m; i0 += kChunk)
        {
            const int cnt = imin(kChunk, m - i0);
            loadPoints(f, u, v, idx, i0, cnt, du, dv);
            evalChunk(f, tier, du, dv, C, d);
            onChunk(idx, i0, cnt, C, d, du, dv);
        }
    }
}

static void evalBatch(const CornerModel& f, const float* u, const float* v, int n, float* C, float* const* dC,
               unsigned char* tier, const KernelScratch& sc)
{
    forEachChunk(f, u, v, n, tier, sc,
        [&](int i, float s) {
            C[i] = s;
            for (int q = 0; q < NGEOM; q++) dC[q][i] = 0.f;
        },
        [&](const int* idx, int i0, int cnt, FloatChunk& cC, FloatChunk* cd, const FloatChunk&, const FloatChunk&) {
            for (int j = 0; j < cnt; j++)
            {
                const int i = idx ? idx[i0 + j] : i0 + j;
                C[i] = cC[j];
                for (int q = 0; q < NGEOM; q++) dC[q][i] = cd[q][j];
            }
        });
}

static void pixelAverage(const CornerModel& f, const float* u, const float* v, int n, const float* qx, const float* qy,
                  const float* qw, int nq, float* C, float* const* dC, const KernelScratch& sc)
{
    for (int m = 0; m < n; m++)
    {
        C[m] = 0.f;
        for (int i = 0; i < NGEOM; i++) dC[i][m] = 0.f;
    }
    for (int q = 0; q < nq; q++)
    {
        for (int m = 0; m < n; m++) { sc.uq[m] = u[m] + qx[q]; sc.vq[m] = v[m] + qy[q]; }
        evalBatch(f, sc.uq, sc.vq, n, sc.Cq, sc.dCq, sc.tierq, sc);
        const float w = qw[q];
        for (int m = 0; m < n; m++) C[m] += w * sc.Cq[m];
        for (int i = 0; i < NGEOM; i++)
        {
            float* d = dC[i];
            const float* e = sc.dCq[i];
            for (int m = 0; m < n; m++) d[m] += w * e[m];
        }
    }
}

//! per-lane partial sums of the normal equations
struct ChunkSums
{
    LaneAcc dd[NGEOM][NGEOM], dC[NGEOM], d1[NGEOM], dr[NGEOM], CC, C1, Cr, r1;
    double rr = 0;

    //! adds the pixels of one chunk; lanes beyond cnt must have C = d = r = 0
    SUBPIX_CHUNK_INLINE void add(int ng, const FloatChunk& C, const FloatChunk* d, const FloatChunk& r)
    {
        for (int a = 0; a < ng; a++)
        {
            for (int b = a; b < ng; b++) dd[a][b].addProduct(d[a], d[b]);
            dC[a].addProduct(d[a], C);
            d1[a].add(d[a]);
            dr[a].addProduct(d[a], r);
        }
        addStep(C, r);
    }
    //! the same for a chunk far from both edges (d = 0)
    SUBPIX_CHUNK_INLINE void addStep(const FloatChunk& C, const FloatChunk& r)
    {
        CC.addProduct(C, C); C1.add(C); Cr.addProduct(C, r); r1.add(r);
        // the cost in double: the fit compares costs to 1e-6 (a chunk's squares summed in float)
        rr += laneSum(r * r);
    }
};

//! J = (lambda dC, C, 1): the sums of the step pixels (far: C = s, dC = 0) are in far*
static void finish(const CornerModel& f, const ChunkSums& cs, int ng, int n, double farN, double farC, double farCr, double farR,
            double farRR, NormalSums& out)
{
    for (int i = 0; i < NPARAMS; i++)
    {
        out.g[i] = 0;
        for (int j = 0; j < NPARAMS; j++) out.A[i][j] = 0;
    }
    const double l = f.p[P_GAIN];
    for (int a = 0; a < ng; a++)
    {
        for (int b = a; b < ng; b++) out.A[a][b] = out.A[b][a] = l * l * cs.dd[a][b].sum();
        out.A[a][P_GAIN] = out.A[P_GAIN][a] = l * cs.dC[a].sum();
        out.A[a][P_OFFSET] = out.A[P_OFFSET][a] = l * cs.d1[a].sum();
        out.g[a] = l * cs.dr[a].sum();
    }
    out.A[P_GAIN][P_GAIN] = cs.CC.sum() + farN;  // C^2 = 1 for a far pixel
    out.A[P_GAIN][P_OFFSET] = out.A[P_OFFSET][P_GAIN] = cs.C1.sum() + farC;
    out.A[P_OFFSET][P_OFFSET] = n;
    out.g[P_GAIN] = cs.Cr.sum() + farCr;
    out.g[P_OFFSET] = cs.r1.sum() + farR;
    out.cost = cs.rr + farRR;
}

//! per-lane partial sums of the normal equations with the illumination planes: the columns
//! J = (Lambda dC[0..ng), C, 1, u, v, u C, v C) (m = ng + NLINEAR of them) and their products
struct PlaneSums
{
    enum { M = NGEOM + NLINEAR };
    LaneAcc JJ[M][M], Jr[M];
    double rr = 0;

    //! adds one chunk's columns first..m; lanes beyond cnt must be 0 in J and r
    SUBPIX_CHUNK_INLINE void add(const FloatChunk* J, int first, int m, const FloatChunk& r)
    {
        for (int a = first; a < m; a++)
        {
            for (int b = a; b < m; b++) JJ[a][b].addProduct(J[a], J[b]);
            Jr[a].addProduct(J[a], r);
        }
        rr += laneSum(r * r);
    }
};

/** The sums of one chunk of the illumination path: the pixels at (pu, pv) with gray values g (valid:
1 in the lanes that hold a pixel, 0 in the padding, whose pu, pv, g are 0; full: no padding), their
C_f and (geometric: ng columns, else far from both edges, dC = 0) Jacobian columns d. */
SUBPIX_CHUNK_INLINE void planeSums(const CornerModel& f, const FloatChunk& pu, const FloatChunk& pv, const FloatChunk& g,
                                   const FloatChunk& valid, bool full, const FloatChunk& C, const FloatChunk* d, int ng,
                                   bool geometric, PlaneSums& ps)
{
    const float lam = (float)f.p[P_GAIN], lu = (float)f.p[P_GAIN_U], lv = (float)f.p[P_GAIN_V];
    const float kap = (float)f.p[P_OFFSET], ku = (float)f.p[P_OFFSET_U], kv = (float)f.p[P_OFFSET_V];
    const FloatChunk Cv = full ? C : C * valid;
    const FloatChunk Lambda = lam + lu * pu + lv * pv;
    FloatChunk r = kap + ku * pu + kv * pv + Lambda * C - g;
    if (!full) r = r * valid;
    FloatChunk J[PlaneSums::M];
    if (geometric)
        for (int a = 0; a < ng; a++) J[a] = full ? Lambda * d[a] : Lambda * d[a] * valid;
    J[ng] = Cv; J[ng + 1] = valid; J[ng + 2] = pu; J[ng + 3] = pv; J[ng + 4] = pu * Cv; J[ng + 5] = pv * Cv;
    ps.add(J, geometric ? 0 : ng, ng + NLINEAR, r);
}

//! the illumination path's lane sums to the normal equations (geometric column a to parameter a,
//! linear column ng + l to P_GAIN + l)
static void finishPlanes(const PlaneSums& ps, int ng, NormalSums& out)
{
    for (int i = 0; i < NPARAMS; i++)
    {
        out.g[i] = 0;
        for (int j = 0; j < NPARAMS; j++) out.A[i][j] = 0;
    }
    const int m = ng + NLINEAR;
    for (int a = 0; a < m; a++)
    {
        const int pa = a < ng ? a : P_GAIN + (a - ng);
        for (int b = a; b < m; b++)
        {
            const int pb = b < ng ? b : P_GAIN + (b - ng);
            out.A[pa][pb] = out.A[pb][pa] = ps.JJ[a][b].sum();
        }
        out.g[pa] = ps.Jr[a].sum();
    }
    out.cost = ps.rr;
}

//! normal equations with the illumination planes (normalEquations with planes): the pixels in
//! their order, a chunk at a time (evalContiguous)
static void planeNormalEquations(const CornerModel& f, const float* u, const float* v, const float* val, int n, int ng,
                          NormalSums& out)
{
    PlaneSums ps;
    const float x0 = (float)f.p[P_X], y0 = (float)f.p[P_Y];
    FloatChunk C, d[NGEOM];
    for (int i0 = 0; i0 < n; i0 += kChunk)
    {
        const int cnt = imin(kChunk, n - i0);
        const FloatChunk pu = loadContiguous(u, i0, n, 0.f), pv = loadContiguous(v, i0, n, 0.f);
        const FloatChunk g = loadContiguous(val, i0, n, 0.f);
        const bool edges = evalContiguous(f, pu - x0, pv - y0, C, d);
        planeSums(f, pu, pv, g, validLanes(cnt), cnt == kChunk, C, d, ng, edges, ps);
    }
    finishPlanes(ps, ng, out);
}

//! the per-lane sums of the normal equations over the n pixels (u, v, val) in their order, a chunk
//! at a time (evalContiguous: each chunk by its nearest tier); curved edges or straight ones (5 columns)
template<bool Curved>
static void normalSums(const CornerModel& f, const float* u, const float* v, const float* val, int n, ChunkSums& cs)
{
    const int ng = Curved ? (int)NGEOM : (int)P_CURV_A;  // (the columns before the curvatures)
    const float lambda = (float)f.p[P_GAIN], kappa = (float)f.p[P_OFFSET];
    const float x0 = (float)f.p[P_X], y0 = (float)f.p[P_Y];
    FloatChunk C, d[NGEOM];
    for (int i0 = 0; i0 < n; i0 += kChunk)
    {
        const int cnt = imin(kChunk, n - i0);
        const FloatChunk du = loadContiguous(u, i0, n, x0), dv = loadContiguous(v, i0, n, y0);
        const FloatChunk g = loadContiguous(val, i0, n, 0.f);
        const bool edges = evalContiguous<Curved>(f, du, dv, C, d);
        FloatChunk r = kappa + lambda * C - g;
        if (cnt < kChunk)
        {
            // padding lanes contribute nothing
            const FloatChunk valid = validLanes(cnt);
            C = C * valid; r = r * valid;
            if (edges) for (int q = 0; q < ng; q++) d[q] = d[q] * valid;
        }
        if (edges) cs.add(ng, C, d, r);
        else cs.addStep(C, r);
    }
}

static void normalEquations(const CornerModel& f, const float* u, const float* v, const float* val, int n, int ng,
                     bool planes, NormalSums& out, const KernelScratch& sc)
{
    if (planes)
    {
        planeNormalEquations(f, u, v, val, n, ng, out);
        return;
    }
    (void)sc;
    ChunkSums cs;
    if (ng == NGEOM) normalSums<true>(f, u, v, val, n, cs);
    else normalSums<false>(f, u, v, val, n, cs);
    finish(f, cs, ng, n, 0, 0, 0, 0, 0, out);
}

static void normalFromColumns(const CornerModel& f, const float* u, const float* v, const float* C, const float* const* dC,
                       const float* val, int n, int ng, bool planes, NormalSums& out)
{
    const float lambda = (float)f.p[P_GAIN], kappa = (float)f.p[P_OFFSET];
    ChunkSums cs;
    PlaneSums ps;
    FloatChunk c, d[NGEOM], r;
    for (int i0 = 0; i0 < n; i0 += kChunk)
    {
        const int cnt = imin(kChunk, n - i0);
        for (int j = 0; j < kChunk; j++)
        {
            const bool in = j < cnt;
            c[j] = in ? C[i0 + j] : 0.f;
            for (int q = 0; q < ng; q++) d[q][j] = in ? dC[q][i0 + j] : 0.f;
            r[j] = in ? kappa + lambda * C[i0 + j] - val[i0 + j] : 0.f;
        }
        if (planes)
            planeSums(f, loadContiguous(u, i0, n, 0.f), loadContiguous(v, i0, n, 0.f), loadContiguous(val, i0, n, 0.f),
                      validLanes(cnt), cnt == kChunk, c, d, ng, true, ps);
        else cs.add(ng, c, d, r);
    }
    if (planes) finishPlanes(ps, ng, out);
    else finish(f, cs, ng, n, 0, 0, 0, 0, 0, out);
}

//! lane-wise minimum and maximum
SUBPIX_CHUNK_INLINE FloatChunk chunkMin(const FloatChunk& a, const FloatChunk& b) { return (a < b).select(a, b); }
SUBPIX_CHUNK_INLINE FloatChunk chunkMax(const FloatChunk& a, const FloatChunk& b) { return (a > b).select(a, b); }

//! stores the first cnt lanes of x at out
SUBPIX_CHUNK_INLINE void storeContiguous(const FloatChunk& x, float* out, int cnt)
{
    if (cnt == kChunk) storeChunk(x, out);
    else storeTail(x, out, cnt);
}

//! the orientation of the vector (x, y) mod pi, in [0, pi], to about 1.5e-3 rad: atan2 by a
//! degree-7 odd polynomial on [0, 1] and octant folding
SUBPIX_CHUNK_INLINE FloatChunk orientationChunk(const FloatChunk& x, const FloatChunk& y)
{
    const float pi = (float)kPi;
    const FloatChunk ax = x.abs(), ay = y.abs();
    const FloatChunk a = chunkMin(ax, ay) / chunkMax(chunkMax(ax, ay), FloatChunk(1e-30f)), s2 = a * a;
    FloatChunk r = ((-0.0464964749f * s2 + 0.15931422f) * s2 - 0.327622764f) * s2 * a + a;
    r = (ay > ax).select(0.5f * pi - r, r);
    r = (x < 0.f).select(pi - r, r);   // the angle of (x, |y|)
    return (y < 0.f).select(pi - r, r); // (x, y) with y < 0: its angle + pi
}

static_assert(kChunk <= kGradientSlack, "the gradients load and store whole chunks past the buffers' values");

static void gradientSums(const GradientInput& in, GradientSums& out)
{
    const int S = in.stride, N = in.stride * in.rows, n = in.n;
    const int NB = kOrientationBins;
    float* gxb = in.scratch;  // the Sobel gradients of the whole buffer (flat: the rim's are not read)
    float* gyb = gxb + N + kGradientSlack;
    float* pgx = gyb + N + kGradientSlack;  // and at the pixels, in their order
    float* pgy = pgx + n + kGradientSlack;
    float* pm2 = pgy + n + kGradientSlack;
    float* pw = pm2 + n;      // the histogram's weight, doubled-angle vector and bin per pixel
    float* pc = pw + n;
    float* ps = pc + n;
    float* pb = ps + n;
    // 1. Sobel (8 x the derivative) at the buffer positions with their 3 x 3 neighbourhood in the
    // buffer: all of them as one flat range, or the rows of the pixels when they are every other one
    // (whole chunks: the lanes past the range read and write the buffers' slack)
    const float* b = in.buf;
    const bool rowWise = in.rowStep > 1 && n > 0;
    const int first = rowWise ? (int)in.v[0] + in.center / S : 1;  // (the centre's row is center / S)
    for (int r = first; r < in.rows - 1; r += rowWise ? in.rowStep : in.rows)
    for (int k0 = r * S + 1, k1 = rowWise ? r * S + S - 1 : N - S - 1; k0 < k1; k0 += kChunk)
    {
        auto at = [&](int o) { return loadChunk(b + k0 + o); };
        const FloatChunk gx = (at(1 - S) + 2.f * at(1) + at(1 + S)) - (at(-1 - S) + 2.f * at(-1) + at(S - 1));
        const FloatChunk gy = (at(S - 1) + 2.f * at(S) + at(S + 1)) - (at(-1 - S) + 2.f * at(-S) + at(1 - S));
        storeChunk(gx, gxb + k0);
        storeChunk(gy, gyb + k0);
    }
    // 2. at the pixels: the gradients in the pixels' order, the squared magnitude (-1 where it is
    // not finite and positive), the largest
    const float fmax = 3.402823466e+38f;  // FLT_MAX
    const FloatChunk zero = FloatChunk::Zero();
    FloatChunk top = zero;
    auto magnitudes = [&](int i0, int cnt, const FloatChunk& gx, const FloatChunk& gy) {
        const FloatChunk m2 = gx * gx + gy * gy;
        const FloatChunk mag2 = ((m2 > 0.f) & (m2 <= fmax)).select(m2, FloatChunk(-1.f));
        top = chunkMax(top, mag2);
        storeContiguous(mag2, pm2 + i0, cnt);
    };
    const int W = S - 2, H = in.rows - 2;
    if (!rowWise && n == W * H)
    {
        // all pixels of the window, in row order: its rows copied (whole chunks, past a row into
        // the next one's place, which that row's copy overwrites, or into the slack)
        for (int j = 0; j < H; j++)
            for (int i = 0; i < W; i += kChunk)
            {
                storeChunk(loadChunk(gxb + (j + 1) * S + 1 + i), pgx + j * W + i);
                storeChunk(loadChunk(gyb + (j + 1) * S + 1 + i), pgy + j * W + i);
            }
        for (int i0 = 0; i0 < n; i0 += kChunk)
            magnitudes(i0, imin(kChunk, n - i0), loadContiguous(pgx, i0, n, 0.f), loadContiguous(pgy, i0, n, 0.f));
    }
    else
        for (int i0 = 0; i0 < n; i0 += kChunk)
        {
            const int cnt = imin(kChunk, n - i0);
            // the pixels' buffer positions (exact in float; the padding's, u = v = 0, the centre's)
            const FloatChunk pos = loadContiguous(in.v, i0, n, 0.f) * (float)S + loadContiguous(in.u, i0, n, 0.f) + (float)in.center;
            FloatChunk gx, gy;
            for (int j = 0; j < kChunk; j++)
            {
                const int k = (int)pos[j];
                gx[j] = gxb[k];
                gy[j] = gyb[k];
            }
            if (cnt < kChunk)
            {
                const ChunkMask valid = validLanes(cnt) > 0.f;
                gx = valid.select(gx, zero); gy = valid.select(gy, zero);
            }
            storeContiguous(gx, pgx + i0, cnt); storeContiguous(gy, pgy + i0, cnt);
            magnitudes(i0, cnt, gx, gy);
        }
    float mag2Max = 0;
    for (int j = 0; j < kChunk; j++) mag2Max = top[j] > mag2Max ? top[j] : mag2Max;
    // 3. the gradients above minShare of the largest, weighted by their squared magnitude (their SNR
    // squared) and the squared taper: the histogram's terms, the normal equations of the point closest
    // to all lines through the pixels orthogonal to their gradients, and the blur's sums
    const float thr = in.minShare * mag2Max, thrBlur = in.blurShare * mag2Max;
    LaneAcc axx, axy, ayy, abx, aby, as1, as2;
    for (int i0 = 0; i0 < n; i0 += kChunk)
    {
        const int cnt = imin(kChunk, n - i0);
        const FloatChunk pu = loadContiguous(in.u, i0, n, 0.f), pv = loadContiguous(in.v, i0, n, 0.f);
        const FloatChunk mag2 = loadContiguous(pm2, i0, n, 0.f);  // (0 in the padding)
        const FloatChunk dx = pu - in.ox, dy = pv - in.oy;
        const FloatChunk taper = 1.f - (dx * dx + dy * dy) * in.invR2;
        const ChunkMask use = (mag2 >= thr) & (taper > 0.f) & (mag2 > 0.f);
        // (the gradients left out are 0: they may be NaN)
        const FloatChunk gx = use.select(loadContiguous(pgx, i0, n, 0.f), zero), gy = use.select(loadContiguous(pgy, i0, n, 0.f), zero);
        const FloatChunk t2 = use.select(taper * taper, zero), wgt = mag2 * t2;
        const FloatChunk txx = t2 * gx * gx, txy = t2 * gx * gy, tyy = t2 * gy * gy;
        // the weight |g|^2 t^2 and the doubled-angle vector it weights, (cos 2 phi, sin 2 phi) |g|^2 t^2
        storeContiguous(wgt, pw + i0, cnt);
        storeContiguous(txx - tyy, pc + i0, cnt);
        storeContiguous(2.f * txy, ps + i0, cnt);
        storeContiguous(orientationChunk(gx, gy) * (float)(NB / kPi), pb + i0, cnt);
        axx.add(txx); axy.add(txy); ayy.add(tyy);
        abx.add(txx * pu + txy * pv); aby.add(txy * pu + tyy * pv);
        const FloatChunk d = mathSqrt(use.select(mag2, zero)) * 0.125f;  // Sobel = 8 x the derivative
        const FloatChunk tb = (mag2 >= thrBlur).select(t2, zero);
        as1.addProduct(tb, d); as2.addProduct(tb * d, d);
    }
    out.gxx = axx.sum(); out.gxy = axy.sum(); out.gyy = ayy.sum(); out.bx = abx.sum(); out.by = aby.sum();
    out.s1g = as1.sum(); out.s2g = as2.sum();
    // 4. the histogram (a scatter: one pixel at a time), of every pixel: those without a weight add
    // zeros to bin 0 (whether a pixel near the threshold has a weight is as good as random: a branch
    // on it costs more than the zeros); a bin's three sums in one vector of doubles
#ifdef SUBPIX_CHUNK_VECTOR
    typedef double BinSums __attribute__((vector_size(32)));  // (weight, cos, sin, 0)
    BinSums bins[NB];
    for (int q = 0; q < NB; q++) bins[q] = BinSums{};
    for (int m = 0; m < n; m++)
        bins[imin(NB - 1, (int)pb[m])] += BinSums{pw[m], pc[m], ps[m], 0.0};  // (pb >= 0)
    for (int q = 0; q < NB; q++) { out.hist[q] = bins[q][0]; out.binC[q] = bins[q][1]; out.binS[q] = bins[q][2]; }
#else
    for (int q = 0; q < NB; q++) out.hist[q] = out.binC[q] = out.binS[q] = 0;
    for (int m = 0; m < n; m++)
    {
        const int bin = imin(NB - 1, (int)pb[m]);  // (pb >= 0)
        out.hist[bin] += pw[m]; out.binC[bin] += pc[m]; out.binS[bin] += ps[m];
    }
#endif
}

/** The pixels (u, v, g - ref) a chunk at a time, with the lanes beyond margin of both lines through
(cx, cy) (far: in the lanes that hold a pixel) and the sides of the lines they are on:
body(pu, pv, gr, far, pa, pb), pa = a > 0, pb = b > 0. */
template<typename Body>
SUBPIX_CHUNK_INLINE void forQuadrantChunks(const float* u, const float* v, const float* g, int n, float cx, float cy,
                                           float sa, float ca, float sb, float cb, float margin, float ref, Body body)
{
    for (int i0 = 0; i0 < n; i0 += kChunk)
    {
        const int cnt = imin(kChunk, n - i0);
        const FloatChunk pu = loadContiguous(u, i0, n, 0.f), pv = loadContiguous(v, i0, n, 0.f);
        const FloatChunk gr = loadContiguous(g, i0, n, ref);
        const FloatChunk du = pu - cx, dv = pv - cy;
        const FloatChunk a = du * sa - dv * ca, b = du * sb - dv * cb;
        ChunkMask far = (a.abs() >= margin) & (b.abs() >= margin);
        if (cnt < kChunk) far = far & (validLanes(cnt) > 0.f);
        body(pu, pv, gr, far, a > 0.f, b > 0.f);
    }
}

template<bool Positions>
static void quadrantSumsT(const float* u, const float* v, const float* g, int n, float cx, float cy, float sa, float ca,
                          float sb, float cb, float margin, float ref, QuadrantSums& out)
{
    LaneAcc an[4], ag[4], au[4], av[4];
    const FloatChunk zero = FloatChunk::Zero(), one(1.f);
    forQuadrantChunks(u, v, g, n, cx, cy, sa, ca, sb, cb, margin, ref,
        [&](const FloatChunk& pu, const FloatChunk& pv, const FloatChunk& gr, const ChunkMask& far, const ChunkMask& pa,
            const ChunkMask& pb) {
            const ChunkMask q[4] = {far & ~pa & ~pb, far & ~pa & pb, far & pa & ~pb, far & pa & pb};
            for (int k = 0; k < 4; k++)
            {
                const FloatChunk ind = q[k].select(one, zero);
                an[k].add(ind); ag[k].addProduct(ind, gr);
                if (Positions) { au[k].addProduct(ind, pu); av[k].addProduct(ind, pv); }
            }
        });
    for (int k = 0; k < 4; k++)
    {
        out.n[k] = an[k].sum(); out.g[k] = ag[k].sum();
        out.u[k] = au[k].sum(); out.v[k] = av[k].sum();
    }
}

static void levelSums(const float* u, const float* v, const float* g, int n, float cx, float cy, float sa, float ca,
                      float sb, float cb, float margin, float ref, LevelSums& out)
{
    LaneAcc an, as, ag, asg, agg;
    const FloatChunk zero = FloatChunk::Zero(), one(1.f);
    forQuadrantChunks(u, v, g, n, cx, cy, sa, ca, sb, cb, margin, ref,
        [&](const FloatChunk&, const FloatChunk&, const FloatChunk& gr, const ChunkMask& far, const ChunkMask& pa,
            const ChunkMask& pb) {
            const FloatChunk ind = far.select(one, zero), s = (pa ^ pb).select(-ind, ind), gi = ind * gr;
            an.add(ind); as.add(s); ag.add(gi); asg.addProduct(s, gr); agg.addProduct(gi, gr);
        });
    out.n = an.sum(); out.s = as.sum(); out.g = ag.sum(); out.sg = asg.sum(); out.gg = agg.sum();
}

static void quadrantSums(const float* u, const float* v, const float* g, int n, float cx, float cy, float sa, float ca,
                         float sb, float cb, float margin, float ref, bool positions, QuadrantSums& out)
{
    if (positions) quadrantSumsT<true>(u, v, g, n, cx, cy, sa, ca, sb, cb, margin, ref, out);
    else quadrantSumsT<false>(u, v, g, n, cx, cy, sa, ca, sb, cb, margin, ref, out);
}

}}} // namespace cv::subpix::SUBPIX_SIMD_NS

namespace cv { namespace subpix { namespace SUBPIX_SIMD_NS {
extern const ModelKernel kKernel;
const ModelKernel kKernel = {SUBPIX_SIMD_NAME, &evalBatch, &pixelAverage, &normalEquations, &normalFromColumns,
                             &gradientSums, &quadrantSums, &levelSums};
}}} // namespace cv::subpix::SUBPIX_SIMD_NS
