// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// solvePnPWeighted: minimises sum_i || w_i (V_i - I)(R q_i + t) ||^2 (object-space collinearity,
// paper Eq. 15), or its whitened form for 2x2 image covariances.
#include "precomp.hpp"
#include "levenberg_marquardt.hpp"
#include "opencv2/opencv_modules.hpp"
#if defined(HAVE_OPENCV_GEOMETRY)      // 5.x: solvePnP, undistortPoints, Rodrigues
#  include "opencv2/geometry.hpp"
#elif defined(HAVE_OPENCV_3D)          // 5.0 pre-releases
#  include "opencv2/3d.hpp"
#elif defined(HAVE_OPENCV_CALIB3D)     // 4.x
#  include "opencv2/calib3d.hpp"
#endif

namespace cv {

#if defined(HAVE_OPENCV_GEOMETRY) || defined(HAVE_OPENCV_3D) || defined(HAVE_OPENCV_CALIB3D)

namespace {

typedef Eigen::Matrix<double, 6, 6> Mat6;
typedef Eigen::Matrix<double, 6, 1> Vec6;

//! N points of cn coordinates (float or double, any of cv::solvePnP's layouts) as double points
template<typename P> std::vector<P> readPoints(InputArray a, int cn, int& n)
{
    Mat m = a.getMat();
    n = m.checkVector(cn, CV_32F);
    if (n < 0) n = m.checkVector(cn, CV_64F);
    std::vector<P> out;
    if (n >= 0) Mat(m.reshape(cn, n)).convertTo(out, CV_64F);
    return out;
}

Matx33d expSO3(const Vec3d& w)
{
    Mat R;
    Rodrigues(Mat(w), R);
    return Matx33d(R);
}

Matx33d skew(const Vec3d& v) { return Matx33d(0, -v[2], v[1], v[2], 0, -v[0], -v[1], v[0], 0); }

//! per-point data of the refinement
struct PnPPoint
{
    Vec3d q, n;        // object point, ray (x, y, 1)
    Matx33d P;         // I - n n^T / n^T n
    double w = 1;      // scalar weight (multiplies the residual)
    bool cov = false;  // whitened with an image covariance
    Matx22d Sn;        // covariance in normalised image coordinates
    Matx23d B;         // orthonormal basis of the plane orthogonal to n
};

//! cost and normal equations at (R, t)
double normalEquations(const std::vector<PnPPoint>& pts, const Matx33d& R, const Vec3d& t, Mat6* A, Vec6* g)
{
    double cost = 0;
    if (A) { A->setZero(); g->setZero(); }
    for (const PnPPoint& p : pts)
    {
        const Vec3d Rq = R * p.q, X = Rq + t;
        const Vec3d e = p.P * X;
        // de/d(omega, t) for R <- exp(omega) R: dX/domega = -[Rq]x, dX/dt = I
        const Matx33d Jw = p.P * (-skew(Rq));
        Eigen::Matrix<double, 3, 6> J;
        for (int r = 0; r < 3; r++)
            for (int c = 0; c < 3; c++) { J(r, c) = Jw(r, c); J(r, 3 + c) = p.P(r, c); }
        if (!p.cov)
        {
            const double w2 = p.w * p.w;
            cost += w2 * e.dot(e);
            if (A)
            {
                const Eigen::Vector3d ee(e[0], e[1], e[2]);
                *A += w2 * J.transpose() * J;
                *g += w2 * J.transpose() * ee;
            }
        }
        else
        {
            // residual in the plane orthogonal to the ray, whitened by its predicted covariance
            // s^2 B M Sn M^T B^T, s = distance along the ray at the current pose
            const double s = p.n.dot(X) / p.n.dot(p.n);
            const Matx23d BM = p.B;  // B * M with M = [I2; 0] is the first two columns of B
            const Matx22d Bm(BM(0, 0), BM(0, 1), BM(1, 0), BM(1, 1));
            const Matx22d C = (s * s) * (Bm * p.Sn * Bm.t());
            Matx22d Om = C.inv(DECOMP_CHOLESKY);
            const Vec2d eb = p.B * e;
            cost += eb.dot(Om * eb);
            if (A)
            {
                Eigen::Matrix<double, 2, 3> Be;
                for (int r = 0; r < 2; r++) for (int c = 0; c < 3; c++) Be(r, c) = p.B(r, c);
                Eigen::Matrix2d O; O << Om(0, 0), Om(0, 1), Om(1, 0), Om(1, 1);
                const Eigen::Matrix<double, 2, 6> Jb = Be * J;
                const Eigen::Vector2d ebe(eb[0], eb[1]);
                *A += Jb.transpose() * O * Jb;
                *g += Jb.transpose() * O * ebe;
            }
        }
    }
    return cost;
}

//! the refinement as a least-squares problem of the module's Levenberg–Marquardt driver
struct PnPProblem
{
    struct State { Matx33d R; Vec3d t; };
    typedef Vec6 Vec;
    struct Normal { Mat6 A; Vec6 g; double cost = 0; };
    const std::vector<PnPPoint>& pts;

    bool accumulate(const State& x, Normal& ne) const
    {
        ne.cost = normalEquations(pts, x.R, x.t, &ne.A, &ne.g);
        return std::isfinite(ne.cost);
    }
    Vec step(const Normal& ne, double mu) const { return subpix::dampedStep<6>(ne.A, ne.g, mu, 0x3f); }
    State update(const State& x, const Vec& d) const
    {
        return State{expSO3(Vec3d(d[0], d[1], d[2])) * x.R, x.t + Vec3d(d[3], d[4], d[5])};
    }
    bool evaluable(const State&) const { return true; }
    bool inBound(const State&) const { return true; }
    bool admissible(const State&, const Vec& d) const { return d.allFinite(); }
    //! relative to the distance of the target: |d|^2 / (1 + |t|)^2
    double stepSize2(const State& x, const Vec& d) const
    {
        const double s = 1 + norm(x.t);
        return d.squaredNorm() / (s * s);
    }
    //! a step below eps ends the iterations whatever it predicts
    double maxSettledDecrease(const Normal&) const { return std::numeric_limits<double>::infinity(); }
    //! after a step taken unevaluated, the normal equations evaluated there
    void linearised(const State& x, double, Normal& ne) const { accumulate(x, ne); }
};

//! the per-point weights: none (all 1), N scalars, or N 2x2 image covariances (Nx4, pixels)
std::vector<PnPPoint> readWeights(InputArray _w, const Mat& K, int n)
{
    std::vector<PnPPoint> all(n);
    Mat W = _w.getMat();
    if (!W.empty())
    {
        Mat Wd;
        W.convertTo(Wd, CV_64F);
        CV_Check(W.total(), checkRange(Wd), "solvePnPWeighted: weights must be finite");
        if ((int)(Wd.total() * Wd.channels()) == n)
        {
            Wd = Wd.reshape(1, n);
            for (int i = 0; i < n; i++)
            {
                CV_Check(Wd.at<double>(i), Wd.at<double>(i) >= 0, "solvePnPWeighted: weights must be non-negative");
                all[i].w = Wd.at<double>(i);
            }
        }
        else if ((int)(Wd.total() * Wd.channels()) == 4 * n)
        {
            Wd = Wd.reshape(1, n);
            const double fx = K.at<double>(0, 0), fy = K.at<double>(1, 1), sk = K.at<double>(0, 1);
            const Matx22d S(1 / fx, -sk / (fx * fy), 0, 1 / fy);  // pixel -> normalised (linear part)
            for (int i = 0; i < n; i++)
            {
                const Matx22d C(Wd.at<double>(i, 0), Wd.at<double>(i, 1), Wd.at<double>(i, 2), Wd.at<double>(i, 3));
                const bool zero = C(0, 0) == 0 && C(0, 1) == 0 && C(1, 0) == 0 && C(1, 1) == 0;
                CV_Check(i, zero || (std::abs(C(0, 1) - C(1, 0)) <= 1e-9 * (std::abs(C(0, 0)) + std::abs(C(1, 1))) &&
                                      C(0, 0) > 0 && determinant(C) > 0),
                         "solvePnPWeighted: covariances must be symmetric positive definite (or all zero for an unused point)");
                all[i].cov = !zero;
                all[i].w = zero ? 0.0 : 1.0;
                all[i].Sn = S * C * S.t();
            }
        }
        else
            CV_Error(Error::StsBadSize, "solvePnPWeighted: weights must be empty, N scalars or N 2x2 covariances (Nx4)");
    }
    return all;
}

//! the refinement's points: those of positive weight, with their rays and the planes orthogonal to them
void refinementPoints(const std::vector<PnPPoint>& all, const std::vector<Point3d>& obj, const std::vector<Point2d>& und,
                      std::vector<PnPPoint>& pts, std::vector<Point3d>& objA, std::vector<Point2d>& undA)
{
    const int n = (int)all.size();
    for (int i = 0; i < n; i++)
    {
        if (!(all[i].w > 0)) continue;
        PnPPoint p = all[i];
        p.q = Vec3d(obj[i].x, obj[i].y, obj[i].z);
        p.n = Vec3d(und[i].x, und[i].y, 1.0);
        p.P = Matx33d::eye() - (1.0 / p.n.dot(p.n)) * (p.n * p.n.t());
        const Vec3d nn = p.n * (1.0 / norm(p.n));
        Vec3d b1 = nn.cross(Vec3d(0, 1, 0));
        b1 *= 1.0 / norm(b1);
        const Vec3d b2 = nn.cross(b1);
        p.B = Matx23d(b1[0], b1[1], b1[2], b2[0], b2[1], b2[2]);
        pts.push_back(p);
        objA.push_back(obj[i]); undA.push_back(und[i]);
    }
}

//! the target's shape: 0 when its points are on a line (degenerate), 1 planar, 2 not planar
int targetShape(const std::vector<Point3d>& objA)
{
    const int m = (int)objA.size();
    Point3d c(0, 0, 0);
    for (const Point3d& q : objA) c += q;
    c *= 1.0 / m;
    Matx33d Cq = Matx33d::zeros();
    for (const Point3d& q : objA) { const Vec3d d(q.x - c.x, q.y - c.y, q.z - c.z); Cq += d * d.t(); }
    Vec3d ev;
    eigen(Cq, ev);  // descending
    if (!(ev[0] > 0) || ev[1] <= 1e-12 * ev[0]) return 0;
    return ev[2] <= 1e-10 * ev[0] ? 1 : 2;
}

//! log of the chi-square survival function P(X > x) for an even number k of degrees of freedom:
//! exp(-x/2) sum_{j < k/2} (x/2)^j / j!, summed in logs (no underflow for large k or x)
double logChi2SurvivalEven(double x, int k)
{
    const double h = 0.5 * std::max(x, 0.0);
    double mx = -HUGE_VAL;
    std::vector<double> terms(k / 2);
    for (int j = 0; j < k / 2; j++)
    {
        terms[j] = (j > 0 ? j * std::log(h) : 0.0) - std::lgamma(j + 1.0) - h;
        mx = std::max(mx, terms[j]);
    }
    double sum = 0;
    for (double lt : terms) sum += std::exp(lt - mx);
    return mx + std::log(sum);
}

//! d(Rodrigues vector)/d(omega) for the left perturbation exp(omega) R, R = exp([r]x): the
//! inverse left Jacobian of SO(3), I - [r]x / 2 + (1/th^2 - (1 + cos th) / (2 th sin th)) [r]x^2
Matx33d rodriguesFromLeft(const Vec3d& r)
{
    const double th = norm(r);
    // the coefficient's series 1/12 + th^2/720 below 1e-4 rad (the closed form cancels there)
    const double c = th < 1e-4 ? 1.0 / 12 + th * th / 720 : 1 / (th * th) - (1 + std::cos(th)) / (2 * th * std::sin(th));
    const Matx33d S = skew(r);
    return Matx33d::eye() - 0.5 * S + c * (S * S);
}

//! the pose's covariance of solvePnPWeightedEx: of (rvec, tvec), and the residual's variance factor
struct PoseCovariance
{
    Matx66d C;
    double factor = 0;
};

//! the correspondences of solvePnPWeighted(Ex), validated once, up front (the constructor), and the
//! pose from them (solve)
class WeightedPnP
{
public:
    WeightedPnP(InputArray obj, InputArray img, InputArray K, InputArray dist, InputArray w);
    //! the pose into (rvec, tvec), from them when useExtrinsicGuess; cov, when asked, its covariance
    bool solve(OutputArray rvec, OutputArray tvec, bool useExtrinsicGuess, TermCriteria criteria, PoseCovariance* cov) const;

private:
    std::vector<PnPPoint> pts_;  // the points with a weight, as the refinement uses them
    std::vector<Point3d> objA_;  // their object points and undistorted, normalised image points
    std::vector<Point2d> undA_;
};

WeightedPnP::WeightedPnP(InputArray _obj, InputArray _img, InputArray _K, InputArray _dist, InputArray _w)
{
    int n = 0, ni = 0;
    const std::vector<Point3d> obj = readPoints<Point3d>(_obj, 3, n);
    CV_Check(n, n >= 0, "solvePnPWeighted: objectPoints must be N 3D points (vector<Point3f/3d>, Nx3 or Nx1 3-channel, float or double)");
    const std::vector<Point2d> img = readPoints<Point2d>(_img, 2, ni);
    CV_Check(ni, ni >= 0, "solvePnPWeighted: imagePoints must be N 2D points (vector<Point2f/2d>, Nx2 or Nx1 2-channel, float or double)");
    CV_CheckEQ(n, ni, "solvePnPWeighted: objectPoints and imagePoints must have the same number of points");
    for (int i = 0; i < n; i++)
        CV_Check(i, std::isfinite(obj[i].x) && std::isfinite(obj[i].y) && std::isfinite(obj[i].z) &&
                    std::isfinite(img[i].x) && std::isfinite(img[i].y), "solvePnPWeighted: points must be finite");
    Mat K;
    _K.getMat().convertTo(K, CV_64F);
    CV_Check(K.total(), K.rows == 3 && K.cols == 3, "solvePnPWeighted: cameraMatrix must be 3x3");
    CV_Check(K.at<double>(0, 0), checkRange(K) && std::abs(determinant(K)) > 1e-12 && K.at<double>(0, 0) != 0 && K.at<double>(1, 1) != 0,
             "solvePnPWeighted: cameraMatrix must be finite and non-singular");
    const std::vector<PnPPoint> all = readWeights(_w, K, n);
    // normalised, undistorted image points (paper: correct the distortion first)
    std::vector<Point2d> und;
    if (n > 0) undistortPoints(img, und, K, _dist);
    refinementPoints(all, obj, und, pts_, objA_, undA_);
}

bool WeightedPnP::solve(OutputArray _rvec, OutputArray _tvec, bool useExtrinsicGuess, TermCriteria criteria, PoseCovariance* cov) const
{
    const std::vector<PnPPoint>& pts = pts_;
    const int iters = (criteria.type & TermCriteria::COUNT) ? std::max(0, criteria.maxCount) : 100;
    const double eps = (criteria.type & TermCriteria::EPS) ? std::max(0.0, criteria.epsilon) : 0.0;
    const int m = (int)pts.size();
    // (the covariance needs a residual with degrees of freedom left: 2m - 6 > 0)
    if (m < (cov ? 4 : 3)) return false;
    // geometry of the target: collinear (degenerate), planar or not
    const int shape = targetShape(objA_);
    if (shape == 0) return false;
    const bool planar = shape == 1;
    if (planar && m < 4) return false;

    Vec3d rv, tv;
    if (useExtrinsicGuess)
    {
        Mat r = _rvec.getMat(), t = _tvec.getMat();
        CV_Check(r.total(), r.total() == 3 && t.total() == 3, "solvePnPWeighted: useExtrinsicGuess needs 3-element rvec and tvec");
        Mat rd, td; r.convertTo(rd, CV_64F); t.convertTo(td, CV_64F);
        rv = Vec3d(rd.ptr<double>()); tv = Vec3d(td.ptr<double>());
        CV_Check(rv[0], std::isfinite(rv[0] + rv[1] + rv[2] + tv[0] + tv[1] + tv[2]), "solvePnPWeighted: the extrinsic guess must be finite");
    }
    else
    {
        Mat r0, t0;
        const bool ok = solvePnP(objA_, undA_, Matx33d::eye(), noArray(), r0, t0, false, planar ? SOLVEPNP_IPPE : SOLVEPNP_SQPNP);
        if (!ok || r0.empty()) return false;
        rv = Vec3d(r0.ptr<double>()); tv = Vec3d(t0.ptr<double>());
    }
    // Levenberg–Marquardt on (omega, t), R <- exp(omega) R
    PnPProblem pb{pts};
    PnPProblem::State x{expSO3(rv), tv};
    PnPProblem::Normal ne;
    subpix::LMSettings lm;
    lm.maxIters = iters; lm.eps = eps;
    lm.mu = 1e-6;
    lm.maxRejects = 14;       // damping from 1e-6 up to 1e8: at the minimum
    lm.costTolerance = 0;     // (costs summed in double)
    subpix::levenbergMarquardt(pb, x, ne, lm);
    const Matx33d R = x.R;
    const Vec3d t = x.t;
    Mat6 A = Mat6::Zero();
    Vec6 g = Vec6::Zero();
    const double cost = normalEquations(pts, R, t, cov ? &A : 0, cov ? &g : 0);  // (the information for the covariance only)
    Mat rOut;
    Rodrigues(Mat(R), rOut);
    const Vec3d rr(rOut.ptr<double>());
    if (!(std::isfinite(rr[0] + rr[1] + rr[2] + t[0] + t[1] + t[2]) && std::isfinite(cost)))
        return false;
    if (cov)
    {
        // the inverse of the information J^T W J at the pose, in (omega, t) ...
        const Eigen::LLT<Mat6> llt(A);
        if (llt.info() != Eigen::Success) return false;
        const Mat6 Cw = llt.solve(Mat6::Identity());
        // ... scaled by the residual's variance factor chi^2 / (2m - 6): always for scalar weights
        // (they carry no scale), for covariances only where the residual rejects them as too small
        // (its chi-square test at 1 %: a covariance is not inflated by the test's own noise)
        const int dof = 2 * m - 6;
        cov->factor = cost / dof;
        const bool scale = !pts[0].cov || logChi2SurvivalEven(cost, dof) < std::log(0.01);
        // ... and mapped to (rvec, tvec): d rvec / d omega, d tvec / d t = I
        Matx66d T = Matx66d::eye();
        const Matx33d Jr = rodriguesFromLeft(rr);
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) T(i, j) = Jr(i, j);
        Matx66d C;
        for (int i = 0; i < 6; i++)
            for (int j = 0; j < 6; j++) C(i, j) = (scale ? cov->factor : 1.0) * Cw(i, j);
        cov->C = T * C * T.t();
        cov->C = 0.5 * (cov->C + cov->C.t());  // (symmetric to the last bit)
        if (!checkRange(Mat(cov->C))) return false;
    }
    Mat(rr).copyTo(_rvec);
    Mat(t).copyTo(_tvec);
    return true;
}

} // namespace

bool solvePnPWeighted(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix, InputArray distCoeffs,
                      InputArray weights, OutputArray rvec, OutputArray tvec, bool useExtrinsicGuess, TermCriteria criteria)
{
    CV_INSTRUMENT_REGION();
    return WeightedPnP(objectPoints, imagePoints, cameraMatrix, distCoeffs, weights).solve(rvec, tvec, useExtrinsicGuess,
                                                                                          criteria, 0);
}

bool solvePnPWeightedEx(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix, InputArray distCoeffs,
                        InputArray weights, OutputArray rvec, OutputArray tvec, OutputArray covariance,
                        double& varianceFactor, bool useExtrinsicGuess, TermCriteria criteria)
{
    CV_INSTRUMENT_REGION();
    PoseCovariance c;
    if (!WeightedPnP(objectPoints, imagePoints, cameraMatrix, distCoeffs, weights).solve(rvec, tvec, useExtrinsicGuess,
                                                                                         criteria, &c))
        return false;
    Mat(c.C).copyTo(covariance);
    varianceFactor = c.factor;
    return true;
}

#else

bool solvePnPWeighted(InputArray, InputArray, InputArray, InputArray, InputArray, OutputArray, OutputArray, bool, TermCriteria)
{
    CV_Error(Error::StsNotImplemented, "solvePnPWeighted needs OpenCV's calib3d (4.x) or geometry (5.x) module");
}

bool solvePnPWeightedEx(InputArray, InputArray, InputArray, InputArray, InputArray, OutputArray, OutputArray, OutputArray,
                        double&, bool, TermCriteria)
{
    CV_Error(Error::StsNotImplemented, "solvePnPWeightedEx needs OpenCV's calib3d (4.x) or geometry (5.x) module");
}

#endif

} // namespace cv
