// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// One Levenberg–Marquardt driver for the module's least-squares problems (the corner fit,
// corner_stage.cpp; the weighted PnP, pnp_weighted.cpp), and the one way parameters are held
// fixed: a Cholesky factorisation of the block of the free ones (FreeCholesky).
#ifndef OPENCV_SUBPIX_LEVENBERG_MARQUARDT_HPP
#define OPENCV_SUBPIX_LEVENBERG_MARQUARDT_HPP

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <Eigen/Dense>

namespace cv { namespace subpix {

//! a loop the compiler unrolls completely when its trip count is a constant (the fixed-size
//! factorisations below: their chains of dependent operations overlap only when unrolled)
#if defined(__clang__)
#define SUBPIX_UNROLL _Pragma("unroll")
#elif defined(__GNUC__)
#define SUBPIX_UNROLL _Pragma("GCC unroll 16")
#else
#define SUBPIX_UNROLL
#endif

/** Cholesky factorisation M = L L^T of the block of the free parameters (bit i of free: parameter
i) of a symmetric N x N matrix, damped: of M + mu diag(M) (diagonal entries at least 1e-12 for the
damping); ok = false when that block is not positive definite. The factorisation and the solve run
at the block's size as a compile-time constant (faster than at a run-time size: thresholds.md). */
template<int N> struct FreeCholesky
{
    typedef Eigen::Matrix<double, N, N> Mat;
    typedef Eigen::Matrix<double, N, 1> Vec;
    int n = 0;       // free parameters
    int idx[N];      // their indices, in order
    double L[N][N];  // the factor (lower triangle), in the free parameters' order
    double inv[N];   // 1 / L[i][i]
    bool ok = false;

    FreeCholesky(const Mat& M, unsigned free, double mu = 0)
    {
        for (int i = 0; i < N; i++)
            if ((free >> i) & 1) idx[n++] = i;
        // the damped block's lower triangle, factorised in place
        for (int i = 0; i < n && i < N; i++)  // (i < N: n <= N, which the compiler cannot see)
        {
            for (int j = 0; j <= i; j++) L[i][j] = M(idx[i], idx[j]);
            L[i][i] += mu * std::max(L[i][i], 1e-12);
        }
        ok = factor(std::integral_constant<int, N>());
    }
    //! x = M^-1 b on the free parameters, 0 on the held ones
    Vec solve(const Vec& b) const
    {
        double y[N] = {};  // (the entries past n are not read)
        for (int i = 0; i < n && i < N; i++) y[i] = b[idx[i]];
        solve(y, std::integral_constant<int, N>());
        Vec x = Vec::Zero();
        for (int i = 0; i < n && i < N; i++) x[idx[i]] = y[i];
        return x;
    }
    //! y = L^-1 b on the free parameters, in their order: |y_0..m|^2 = b_M^T (M_MM)^-1 b_M for the
    //! leading m + 1 free parameters M (a factor of the whole block gives every leading block's)
    void forward(const Vec& b, double* y) const
    {
        for (int i = 0; i < n && i < N; i++)
        {
            double s = b[idx[i]];
            for (int k = 0; k < i; k++) s -= L[i][k] * y[k];
            y[i] = s / L[i][i];
        }
    }
    //! column c of L^-1 (free parameters' order; 0 above c): (M^-1)_ij = sum_k y_i[k] y_j[k]
    void inverseColumn(int c, double* y) const
    {
        for (int i = 0; i < c && i < N; i++) y[i] = 0;
        y[c] = inv[c];
        for (int i = c + 1; i < n && i < N; i++)
        {
            double s = 0;
            for (int k = c; k < i; k++) s -= L[i][k] * y[k];
            y[i] = s * inv[i];
        }
    }

private:
    //! the factorisation of the leading K x K block, column by column, each updating the block
    //! after it (the updates are independent of each other)
    template<int K> bool factorFixed()
    {
        SUBPIX_UNROLL for (int j = 0; j < K; j++)
        {
            const double d = L[j][j];
            if (!(d > 0)) return false;  // also NaN
            L[j][j] = std::sqrt(d);
            inv[j] = 1 / L[j][j];
            SUBPIX_UNROLL for (int i = j + 1; i < K; i++) L[i][j] *= inv[j];
            SUBPIX_UNROLL for (int i = j + 1; i < K; i++)
                SUBPIX_UNROLL for (int k = j + 1; k <= i; k++) L[i][k] -= L[i][j] * L[k][j];
        }
        return true;
    }
    //! y = (L L^T)^-1 y on the leading K entries: forward, then back substitution, by columns
    template<int K> void solveFixed(double* y) const
    {
        SUBPIX_UNROLL for (int k = 0; k < K; k++)
        {
            y[k] *= inv[k];
            SUBPIX_UNROLL for (int i = k + 1; i < K; i++) y[i] -= L[i][k] * y[k];
        }
        SUBPIX_UNROLL for (int k = K - 1; k >= 0; k--)
        {
            y[k] *= inv[k];
            SUBPIX_UNROLL for (int i = 0; i < k; i++) y[i] -= L[k][i] * y[k];
        }
    }
    // (the dispatch from n to its size K)
    bool factor(std::integral_constant<int, 0>) { return true; }
    template<int K> bool factor(std::integral_constant<int, K>)
    {
        return n == K ? factorFixed<K>() : factor(std::integral_constant<int, K - 1>());
    }
    void solve(double*, std::integral_constant<int, 0>) const {}
    template<int K> void solve(double* y, std::integral_constant<int, K>) const
    {
        if (n == K) solveFixed<K>(y);
        else solve(y, std::integral_constant<int, K - 1>());
    }
};

/** The damped Gauss–Newton step (A + mu diag(A)) delta = -g on the free parameters (0 on the held
ones). Where that block is not positive definite (a rank-deficient Jacobian), the pivoting LDLT of
the same block, which stays finite or gives a non-finite step that the caller rejects. */
template<int N>
Eigen::Matrix<double, N, 1> dampedStep(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, 1>& g,
                                       double mu, unsigned free)
{
#ifdef SUBPIX_MEASURE_EIGEN_LLT
    // the alternative measured against FreeCholesky (doc/results.md, "The solves"): Eigen's
    // fixed-size LLT of the whole matrix with the held rows and columns set to identity; slower
    {
        Eigen::Matrix<double, N, N> M = A;
        Eigen::Matrix<double, N, 1> b = -g;
        for (int i = 0; i < N; i++)
            if ((free >> i) & 1) M(i, i) += mu * std::max(A(i, i), 1e-12);
            else { M.row(i).setZero(); M.col(i).setZero(); M(i, i) = 1; b[i] = 0; }
        const Eigen::LLT<Eigen::Matrix<double, N, N>> llt(M);
        if (llt.info() == Eigen::Success) return llt.solve(b);
    }
#endif
    const FreeCholesky<N> chol(A, free, mu);
    if (chol.ok)
        return chol.solve(-g);
    const int n = chol.n;
    Eigen::MatrixXd M(n, n);
    Eigen::VectorXd rhs(n);
    for (int i = 0; i < n; i++)
    {
        for (int j = 0; j < n; j++) M(i, j) = A(chol.idx[i], chol.idx[j]);
        M(i, i) += mu * std::max(A(chol.idx[i], chol.idx[i]), 1e-12);
        rhs[i] = -g[chol.idx[i]];
    }
    const Eigen::VectorXd x = M.ldlt().solve(rhs);
    Eigen::Matrix<double, N, 1> delta = Eigen::Matrix<double, N, 1>::Zero();
    for (int i = 0; i < n; i++) delta[chol.idx[i]] = x[i];
    return delta;
}

//! the change of the cost sum r^2 that the linearised model predicts for the step delta:
//! 2 g^T delta + delta^T A delta (A = J^T J, g = J^T r)
template<int N>
double linearisedChange(const Eigen::Matrix<double, N, N>& A, const Eigen::Matrix<double, N, 1>& g,
                        const Eigen::Matrix<double, N, 1>& delta)
{
    // (over the parameters that move: the held ones' zeros add nothing)
    int nz = 0, at[N];
    for (int i = 0; i < N; i++)
        if (delta[i] != 0) at[nz++] = i;
    double q = 0;
    for (int a = 0; a < nz; a++)
    {
        const int i = at[a];
        double r = 0;
        for (int b = 0; b < nz; b++) r += A(i, at[b]) * delta[at[b]];
        q += delta[i] * (2 * g[i] + r);
    }
    return q;
}

struct LMSettings
{
    int maxIters = 100;           // steps (each evaluates the problem at most once)
    double eps = 0;               // converged when Problem::stepSize2 of a step is at most eps^2
    double mu = 1e-3;             // initial damping, relative to diag(A)
    int maxRejects = 10;          // consecutive rejected steps before the driver stops
    double costTolerance = 1e-6;  // a step is accepted when its cost is at most (1 + this) x the current one
    //! also converged when the move the steps have left, were they to shrink on at the rate q of this
    //! step to the previous (undamped) one, s q / (1 - q), is at most eps (q at most 1/2)
    bool rateTest = false;
    //! false: no step is evaluated; the one step that ends the iterations (below eps) is taken on the
    //! linearised model, any other ends them where they are (LM_MAX_ITER) — a last step near the minimum
    bool evaluateSteps = true;
    //! true: ne holds the normal equations at x already (the caller evaluated them, e.g. with a test
    //! of its own) and the driver does not evaluate x again
    bool startEvaluated = false;
};

enum LMStatus { LM_CONVERGED, LM_MAX_ITER, LM_DIVERGED, LM_INVALID };

struct LMResult
{
    LMStatus status = LM_MAX_ITER;
    int evaluations = 0;      // of the normal equations, the one at the start included
    bool linearStep = false;  // the last step was taken without evaluating the problem (Problem::linearised)
};

/** Levenberg–Marquardt from x (updated in place); ne receives the normal equations at the final x:
evaluated there, or — after a converged step below eps, taken without evaluating the problem again
as cv::cornerSubPix takes its last step — those of the point before, moved to x by the problem
(Problem::linearised). The problem provides

    typedef ... State;  typedef ... Vec;  Normal, with members A, g (J^T J, J^T r) and cost (sum r^2)
    bool accumulate(const State& x, Normal& ne)  the normal equations at x; false: x is not evaluable
    Vec step(const Normal& ne, double mu)         the damped step (dampedStep over the free parameters)
    State update(const State& x, const Vec& d)    x moved by d
    bool evaluable(const State& x)                the problem can be evaluated at x (a step below eps is
                                                  taken unevaluated only to such an x)
    bool inBound(const State& x)                  x is inside the region the caller allows (e.g. maxShift)
    bool admissible(const State& x, const Vec& d) a step that may be tried (finite, inside the model's domain)
    double stepSize2(const State& x, const Vec& d) the squared size that eps bounds
    double maxSettledDecrease(const Normal& ne)   a step below eps ends the iterations only when the cost
                                                  decrease the linearised model predicts for it is at most
                                                  this (a corner that stays put while the other parameters
                                                  still move, a blur far from its value, has not converged)
    void linearised(const State& x, double change, Normal& ne)  ne, of the point before, made the normal
                                                  equations at x after a step taken unevaluated (change:
                                                  the linearised model's change of the cost)

The damping follows the gain ratio of each accepted step (Nielsen 1999: the actual over the
predicted decrease); each rejected step multiplies it by 10. Stops: a step of size at most eps
(or, with the rate test, one whose steps left are) whose predicted decrease is within
maxSettledDecrease (LM_CONVERGED); a rejected step within 10 eps
(at the minimum: LM_CONVERGED); more than maxRejects rejected steps in a row (LM_CONVERGED at a
minimum, LM_DIVERGED when the steps kept leaving the bound); maxIters steps (LM_MAX_ITER); a start
that cannot be evaluated (LM_INVALID). */
template<class Problem, class State, class Normal>
LMResult levenbergMarquardt(Problem& pb, State& x, Normal& ne, const LMSettings& s)
{
    LMResult res;
    if (!s.startEvaluated)
    {
        if (!pb.accumulate(x, ne)) { res.status = LM_INVALID; return res; }
        res.evaluations++;
    }
    double mu = s.mu;
    int rejects = 0;
    double prevSize2 = 0;  // the last accepted step's size^2, when the damping did not rise after it
    Normal trial;
    for (int it = 0; it < s.maxIters; it++)
    {
        const typename Problem::Vec delta = pb.step(ne, mu);
        const State xn = pb.update(x, delta);
        const double size2 = pb.stepSize2(x, delta);
        const bool inBound = pb.inBound(xn);
        const double q = prevSize2 > 0 ? std::sqrt(size2 / prevSize2) : 1.0;
        const double change = linearisedChange(ne.A, ne.g, delta);
        // (a step below eps, or one the rate test has seen shrink enough: the other parameters must
        // be still too)
        const bool still = -change <= pb.maxSettledDecrease(ne);
        const bool small = size2 <= s.eps * s.eps && still;
        const bool settled = small || (s.rateTest && still && q <= 0.5 && size2 * q * q <= s.eps * s.eps * (1 - q) * (1 - q));
        if (settled && inBound && pb.evaluable(xn))
        {
            x = xn;
            pb.linearised(x, change, ne);
            res.status = LM_CONVERGED;
            res.linearStep = true;
            return res;
        }
        if (!s.evaluateSteps) return res;  // (LM_MAX_ITER, x where it was)
        bool accepted = false;
        if (inBound && pb.admissible(xn, delta) && pb.accumulate(xn, trial))
        {
            res.evaluations++;
            // (costs summed from float residuals: changes below costTolerance of them are rounding)
            accepted = std::isfinite(trial.cost) && trial.cost <= ne.cost * (1 + s.costTolerance);
        }
        if (!accepted)
        {
            if (inBound && size2 <= 100 * s.eps * s.eps)
            {
                res.status = LM_CONVERGED;  // a step within 10 eps that does not lower the cost
                return res;
            }
            mu *= 10;
            prevSize2 = 0;
            if (++rejects > s.maxRejects)
            {
                res.status = inBound ? LM_CONVERGED : LM_DIVERGED;
                return res;
            }
            continue;
        }
        rejects = 0;
        // a poor gain ratio (a step that overshoots along a curved valley) raises the damping
        const double predicted = -change;
        const double ratio = predicted > 0 ? (ne.cost - trial.cost) / predicted : 0.0;
        mu = std::max(mu * std::max(1.0 / 3, 1 - std::pow(2 * ratio - 1, 3)), 1e-10);
        prevSize2 = ratio >= 0.5 ? size2 : 0.0;
        x = xn;
        ne = trial;
        if (small)
        {
            res.status = LM_CONVERGED;
            return res;
        }
    }
    return res;
}

}} // namespace cv::subpix

#endif
