// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.
#include "test_precomp.hpp"
#include "../src/levenberg_marquardt.hpp"

namespace opencv_test { namespace {
using namespace cv::subpix;

//! Rosenbrock's function as least squares, r = (10 (y - x^2), 1 - x), minimum 0 at (1, 1); the
//! parameters free (bit mask) and a bound |(x, y) - start| <= radius
struct Rosenbrock
{
    typedef Eigen::Vector2d Vec;
    struct State { double x, y; };
    struct Normal { Eigen::Matrix2d A; Eigen::Vector2d g; double cost = 0; };
    unsigned free = 3;
    State start{-1.2, 1.0};
    double radius = 1e9;
    int evaluations = 0;

    bool accumulate(const State& s, Normal& ne)
    {
        evaluations++;
        const Eigen::Vector2d r(10 * (s.y - s.x * s.x), 1 - s.x);
        Eigen::Matrix2d J;
        J << -20 * s.x, 10, -1, 0;
        ne.A = J.transpose() * J;
        ne.g = J.transpose() * r;
        ne.cost = r.squaredNorm();
        return true;
    }
    Vec step(const Normal& ne, double mu) const { return dampedStep<2>(ne.A, ne.g, mu, free); }
    State update(const State& s, const Vec& d) const { return State{s.x + d[0], s.y + d[1]}; }
    bool evaluable(const State&) const { return true; }
    bool inBound(const State& s) const { return std::hypot(s.x - start.x, s.y - start.y) <= radius; }
    bool admissible(const State&, const Vec& d) const { return d.allFinite(); }
    double stepSize2(const State&, const Vec& d) const { return d.squaredNorm(); }
    double maxSettledDecrease(const Normal&) const { return std::numeric_limits<double>::infinity(); }
    //! a step taken unevaluated: the linearised cost (A and g stay the point's before it)
    double lastChange = 0;
    void linearised(const State&, double change, Normal& ne) { lastChange = change; ne.cost += change; }
};

TEST(Subpix_LevenbergMarquardt, finds_the_rosenbrock_minimum)
{
    Rosenbrock pb;
    Rosenbrock::State x = pb.start;
    Rosenbrock::Normal ne;
    LMSettings s;
    s.eps = 1e-10;
    const LMResult r = levenbergMarquardt(pb, x, ne, s);
    EXPECT_EQ(LM_CONVERGED, r.status);
    EXPECT_NEAR(1.0, x.x, 1e-8);
    EXPECT_NEAR(1.0, x.y, 1e-8);
    EXPECT_EQ(pb.evaluations, r.evaluations);
    EXPECT_LT(r.evaluations, 60);
}

TEST(Subpix_LevenbergMarquardt, rate_test_stops_when_the_steps_left_are_below_eps)
{
    // the steps near the minimum shrink quadratically: the rate test stops a step or two earlier,
    // its last step taken on the linearised model, and still within eps of the minimum
    const double eps = 1e-6;
    Rosenbrock plain, rate;
    Rosenbrock::State xp = plain.start, xr = rate.start;
    Rosenbrock::Normal np, nr;
    LMSettings s;
    s.eps = eps;
    const LMResult rp = levenbergMarquardt(plain, xp, np, s);
    s.rateTest = true;
    const LMResult rr = levenbergMarquardt(rate, xr, nr, s);
    EXPECT_EQ(LM_CONVERGED, rr.status);
    EXPECT_LT(rr.evaluations, rp.evaluations);
    EXPECT_LT(std::hypot(xr.x - 1, xr.y - 1), eps);
    // the last step was not evaluated: the problem's linearised() moved the cost of the point
    // before it by the change the linearised model predicts, to about the cost there
    ASSERT_TRUE(rr.linearStep);
    EXPECT_EQ(rate.evaluations, rr.evaluations);
    Rosenbrock::Normal at;
    rate.accumulate(xr, at);
    const double before = nr.cost - rate.lastChange;
    EXPECT_GT(before, at.cost);
    EXPECT_NEAR(nr.cost, at.cost, 1e-3 * (before - at.cost));
}

TEST(Subpix_LevenbergMarquardt, holds_the_parameters_that_are_not_free)
{
    // y held at 1: the minimum over x of 100 (1 - x^2)^2 + (1 - x)^2 from x = -1.2 is near x = -1
    Rosenbrock pb;
    pb.free = 1;
    Rosenbrock::State x = pb.start;
    Rosenbrock::Normal ne;
    LMSettings s;
    s.eps = 1e-12;
    EXPECT_EQ(LM_CONVERGED, levenbergMarquardt(pb, x, ne, s).status);
    EXPECT_EQ(1.0, x.y);
    // d/dx: -400 x (1 - x^2) - 2 (1 - x) = 0
    EXPECT_NEAR(0.0, -400 * x.x * (1 - x.x * x.x) - 2 * (1 - x.x), 1e-6);
    EXPECT_LT(x.x, -0.9);
}

TEST(Subpix_LevenbergMarquardt, stops_at_max_iterations_and_at_the_bound)
{
    Rosenbrock pb;
    Rosenbrock::State x = pb.start;
    Rosenbrock::Normal ne;
    LMSettings s;
    s.maxIters = 2;
    EXPECT_EQ(LM_MAX_ITER, levenbergMarquardt(pb, x, ne, s).status);
    // a bound the minimum is outside of: every step that leaves it is rejected until the damping
    // keeps the steps inside; the result stays inside
    Rosenbrock bounded;
    bounded.radius = 0.3;
    x = bounded.start;
    s.maxIters = 100;
    levenbergMarquardt(bounded, x, ne, s);
    EXPECT_LE(std::hypot(x.x - bounded.start.x, x.y - bounded.start.y), 0.3);
    Rosenbrock none = bounded;
    none.radius = -1;  // no point is inside: the first step already leaves, and so do all others
    x = none.start;
    EXPECT_EQ(LM_DIVERGED, levenbergMarquardt(none, x, ne, s).status);
    EXPECT_EQ(none.start.x, x.x);
}

//! r = (a - b^2, 10 (b - 2)), minimum 0 at (4, 2); the step size that eps bounds is a's alone (as the
//! corner fit's is the corner's): from (0, 0) the first step moves b by 2 and a not at all
struct StillFirstStep
{
    typedef Eigen::Vector2d Vec;
    struct State { double a, b; };
    struct Normal { Eigen::Matrix2d A; Eigen::Vector2d g; double cost = 0; };

    bool accumulate(const State& s, Normal& ne) const
    {
        const Eigen::Vector2d r(s.a - s.b * s.b, 10 * (s.b - 2));
        Eigen::Matrix2d J;
        J << 1, -2 * s.b, 0, 10;
        ne.A = J.transpose() * J;
        ne.g = J.transpose() * r;
        ne.cost = r.squaredNorm();
        return true;
    }
    Vec step(const Normal& ne, double mu) const { return dampedStep<2>(ne.A, ne.g, mu, 3); }
    State update(const State& s, const Vec& d) const { return State{s.a + d[0], s.b + d[1]}; }
    bool evaluable(const State&) const { return true; }
    bool inBound(const State&) const { return true; }
    bool admissible(const State&, const Vec& d) const { return d.allFinite(); }
    double stepSize2(const State&, const Vec& d) const { return d[0] * d[0]; }
    //! (as a share of the cost; infinite: no test)
    double settledShare = std::numeric_limits<double>::infinity();
    double maxSettledDecrease(const Normal& ne) const { return settledShare * ne.cost; }
    void linearised(const State&, double change, Normal& ne) const { ne.cost += change; }
};

TEST(Subpix_LevenbergMarquardt, a_still_parameter_is_not_convergence_while_the_others_move)
{
    StillFirstStep pb;
    StillFirstStep::Normal ne;
    LMSettings s;
    s.eps = 1e-6;
    s.mu = 1e-12;
    // without the test of the predicted decrease: stopped at the first step, a = 0 (4 at the minimum)
    StillFirstStep::State x{0, 0};
    LMResult r = levenbergMarquardt(pb, x, ne, s);
    EXPECT_EQ(1, r.evaluations);
    EXPECT_NEAR(0.0, x.a, 1e-6);
    EXPECT_NEAR(2.0, x.b, 1e-6);
    // with it (the step's predicted decrease is the whole cost): on to the minimum
    pb.settledShare = 0.01;
    x = StillFirstStep::State{0, 0};
    r = levenbergMarquardt(pb, x, ne, s);
    EXPECT_EQ(LM_CONVERGED, r.status);
    EXPECT_GT(r.evaluations, 1);
    EXPECT_NEAR(4.0, x.a, 1e-5);
    EXPECT_NEAR(2.0, x.b, 1e-5);
    // the rate test too ends the iterations only where the predicted decrease is within it
    s.rateTest = true;
    x = StillFirstStep::State{0, 0};
    r = levenbergMarquardt(pb, x, ne, s);
    EXPECT_EQ(LM_CONVERGED, r.status);
    EXPECT_NEAR(4.0, x.a, 1e-5);
    EXPECT_NEAR(2.0, x.b, 1e-5);
}

TEST(Subpix_LevenbergMarquardt, free_cholesky_solves_the_free_block)
{
    Eigen::Matrix3d M;
    M << 4, 1, 2, 1, 3, 0, 2, 0, 5;
    const Eigen::Vector3d b(1, 2, 3);
    // all free: M^-1 b
    const FreeCholesky<3> all(M, 7);
    ASSERT_TRUE(all.ok);
    EXPECT_LT((M * all.solve(b) - b).norm(), 1e-12);
    // parameter 1 held: the block {0, 2} alone, 0 at parameter 1
    const FreeCholesky<3> held(M, 5);
    ASSERT_TRUE(held.ok);
    const Eigen::Vector3d x = held.solve(b);
    EXPECT_EQ(0.0, x[1]);
    EXPECT_NEAR(4 * x[0] + 2 * x[2], 1.0, 1e-12);
    EXPECT_NEAR(2 * x[0] + 5 * x[2], 3.0, 1e-12);
    // not positive definite: ok = false, and dampedStep falls back to the pivoting LDLT (finite)
    Eigen::Matrix3d S;
    S << 1, 2, 0, 2, 1, 0, 0, 0, 1;
    EXPECT_FALSE(FreeCholesky<3>(S, 7).ok);
    EXPECT_TRUE(dampedStep<3>(S, b, 0.0, 7).allFinite());
}

TEST(Subpix_LevenbergMarquardt, free_cholesky_at_every_block_size)
{
    // a random symmetric positive definite 13 x 13 matrix; for free blocks of every size (the
    // fixed-size factorisations): the solve against a dense LDLT of the block, and the inverse's
    // entries from the columns of L^-1 (the position covariance), the leading blocks' quadratic
    // forms from L^-1 b (the score test of the illumination planes)
    cv::RNG rng(13);
    Eigen::Matrix<double, 13, 40> J;
    for (int i = 0; i < 13; i++)
        for (int j = 0; j < 40; j++) J(i, j) = rng.gaussian(1.0);
    const Eigen::Matrix<double, 13, 13> M = J * J.transpose();
    Eigen::Matrix<double, 13, 1> b;
    for (int i = 0; i < 13; i++) b[i] = rng.gaussian(1.0);
    for (int n = 1; n <= 13; n++)
    {
        unsigned free = 0;
        for (int k = 0; k < n;)  // n distinct parameters, at random
        {
            const unsigned bit = 1u << rng.uniform(0, 13);
            if (!(free & bit)) { free |= bit; k++; }
        }
        const FreeCholesky<13> chol(M, free);
        ASSERT_TRUE(chol.ok) << n;
        ASSERT_EQ(n, chol.n);
        Eigen::MatrixXd B(n, n);
        Eigen::VectorXd bb(n);
        for (int i = 0; i < n; i++)
        {
            bb[i] = b[chol.idx[i]];
            for (int j = 0; j < n; j++) B(i, j) = M(chol.idx[i], chol.idx[j]);
        }
        const Eigen::VectorXd ref = B.ldlt().solve(bb);
        const Eigen::Matrix<double, 13, 1> x = chol.solve(b);
        for (int i = 0; i < 13; i++)
        {
            if (!((free >> i) & 1)) { EXPECT_EQ(0.0, x[i]); }
        }
        for (int i = 0; i < n; i++) EXPECT_NEAR(ref[i], x[chol.idx[i]], 1e-9 * (1 + std::abs(ref[i]))) << n;
        const Eigen::MatrixXd inv = B.inverse();
        double y0[13], y1[13];
        chol.inverseColumn(0, y0);
        chol.inverseColumn(n > 1 ? 1 : 0, y1);
        double s00 = 0, s01 = 0;
        for (int k = 0; k < n; k++) { s00 += y0[k] * y0[k]; s01 += y0[k] * y1[k]; }
        EXPECT_NEAR(inv(0, 0), s00, 1e-9 * std::abs(inv(0, 0))) << n;
        EXPECT_NEAR(inv(0, n > 1 ? 1 : 0), s01, 1e-9 * (std::abs(inv(0, 0)) + 1e-12)) << n;
        // forward: |L^-1 b|^2 over the leading m free parameters is b_M^T (B_MM)^-1 b_M
        double y[13], q = 0;
        chol.forward(b, y);
        for (int m = 1; m <= n; m++)
        {
            q += y[m - 1] * y[m - 1];
            const double qm = bb.head(m).dot(B.topLeftCorner(m, m).ldlt().solve(bb.head(m)));
            EXPECT_NEAR(qm, q, 1e-9 * (1 + std::abs(qm))) << n << " " << m;
        }
    }
}

// 25 iterations from the start: near the minimum, still moving (x and its normal equations)
static void nearTheMinimum(Rosenbrock& pb, Rosenbrock::State& x, Rosenbrock::Normal& ne)
{
    LMSettings s;
    s.eps = 1e-12;
    s.maxIters = 25;
    ASSERT_EQ(LM_MAX_ITER, levenbergMarquardt(pb, x, ne, s).status);
}

TEST(Subpix_LevenbergMarquardt, a_start_whose_normal_equations_are_known)
{
    // the driver started at a point whose normal equations the caller has (startEvaluated) does not
    // evaluate it again: near the minimum, with eps above the first step, it ends at that step
    // (taken on the linearised model) without evaluating anything; without startEvaluated it
    // evaluates the start once
    Rosenbrock pb;
    Rosenbrock::State x = pb.start;
    Rosenbrock::Normal ne;
    ASSERT_NO_FATAL_FAILURE(nearTheMinimum(pb, x, ne));
    LMSettings c;
    const Rosenbrock::Vec d = pb.step(ne, c.mu);
    c.eps = 2 * std::sqrt(d.squaredNorm());
    c.startEvaluated = true;
    Rosenbrock known = pb;
    known.evaluations = 0;
    Rosenbrock::State xk = x;
    Rosenbrock::Normal nk = ne;
    LMResult r = levenbergMarquardt(known, xk, nk, c);
    EXPECT_EQ(LM_CONVERGED, r.status);
    EXPECT_EQ(0, known.evaluations);
    EXPECT_EQ(0, r.evaluations);
    EXPECT_TRUE(r.linearStep);
    EXPECT_NEAR(x.x + d[0], xk.x, 1e-15);
    c.startEvaluated = false;
    Rosenbrock fresh = pb;
    fresh.evaluations = 0;
    Rosenbrock::State xf = x;
    Rosenbrock::Normal nf;
    r = levenbergMarquardt(fresh, xf, nf, c);
    EXPECT_EQ(LM_CONVERGED, r.status);
    EXPECT_EQ(1, fresh.evaluations);
    EXPECT_EQ(1, r.evaluations);
    EXPECT_NEAR(xk.x, xf.x, 1e-12);
}

TEST(Subpix_LevenbergMarquardt, a_last_step_without_evaluations)
{
    // LMSettings::evaluateSteps = false (the corner fit's final step): a step below eps is taken
    // on the linearised model; a larger one ends the iterations where they are; nothing evaluated
    Rosenbrock pb;
    Rosenbrock::State x = pb.start;
    Rosenbrock::Normal ne;
    ASSERT_NO_FATAL_FAILURE(nearTheMinimum(pb, x, ne));
    LMSettings last;
    last.startEvaluated = true;
    last.maxIters = 1;
    last.mu = 1e-9;
    last.evaluateSteps = false;
    const Rosenbrock::Vec d = pb.step(ne, last.mu);
    // eps above the step: taken, unevaluated
    last.eps = 2 * std::sqrt(d.squaredNorm());
    Rosenbrock a = pb;
    a.evaluations = 0;
    Rosenbrock::State xa = x;
    Rosenbrock::Normal na = ne;
    LMResult r = levenbergMarquardt(a, xa, na, last);
    EXPECT_EQ(LM_CONVERGED, r.status);
    EXPECT_TRUE(r.linearStep);
    EXPECT_EQ(0, a.evaluations);
    EXPECT_EQ(x.x + d[0], xa.x);
    EXPECT_EQ(ne.cost + a.lastChange, na.cost);
    // eps below it: not taken, nothing evaluated, x and ne as they were
    last.eps = 0.5 * std::sqrt(d.squaredNorm());
    Rosenbrock b = pb;
    b.evaluations = 0;
    Rosenbrock::State xb = x;
    Rosenbrock::Normal nb = ne;
    r = levenbergMarquardt(b, xb, nb, last);
    EXPECT_EQ(LM_MAX_ITER, r.status);
    EXPECT_FALSE(r.linearStep);
    EXPECT_EQ(0, b.evaluations);
    EXPECT_EQ(x.x, xb.x);
    EXPECT_EQ(x.y, xb.y);
    EXPECT_EQ(ne.cost, nb.cost);
}

}} // namespace
