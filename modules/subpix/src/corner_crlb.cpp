// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// cornerPositionCRLB: the Cramér–Rao bound of the corner position from the Fisher information of
// the model (corner_fit.hpp: modelAt, the model's value and Jacobian at a pixel).
#include "precomp.hpp"
#include "corner_fit.hpp"

namespace cv {

namespace {

/** The Fisher information of one pixel's mean, in units of 1/sigma_n^2, when its true level is
only known to be <= a or >= b once beyond them (a Tobit observation, censored on both sides at the
standardised levels za = (a - mu) / sigma_n, zb = (b - mu) / sigma_n): the variance of the score,
the integral of z^2 phi(z) over (za, zb), Phi(zb) - Phi(za) - zb phi(zb) + za phi(za), plus the
censored tails' phi(zb)^2 / (1 - Phi(zb)) + phi(za)^2 / Phi(za); 1 without censoring, 0 far beyond a level. */
double censoredInformation(double za, double zb)
{
    using subpix::normPdf; using subpix::normCdf;
    // (each tail's term phi^2 / Q is about z phi(z) -> 0 where Q underflows)
    auto tail = [](double z) { return z > 35 ? 0.0 : normPdf(z) * normPdf(z) / normCdf(-z); };
    const double inner = normCdf(zb) - normCdf(za) - zb * normPdf(zb) + za * normPdf(za);
    return std::max(0.0, inner + tail(zb) + tail(-za));
}

} // namespace

double cornerPositionCRLB(Point2d corner, double alpha, double beta, double sigma, double gain, double offset,
                          double noiseSigma, Size winSize, const CornerModelParams& params, OutputArray covariance)
{
    CV_INSTRUMENT_REGION();
    using namespace subpix;
    CV_Check(sigma, std::isfinite(sigma) && sigma > 0, "cornerPositionCRLB: sigma must be positive");
    CV_Check(noiseSigma, std::isfinite(noiseSigma) && noiseSigma > 0, "cornerPositionCRLB: noiseSigma must be positive");
    CV_Check(gain, std::isfinite(corner.x) && std::isfinite(corner.y) && std::isfinite(alpha) && std::isfinite(beta) &&
             std::isfinite(gain) && std::isfinite(offset), "cornerPositionCRLB: the corner's parameters must be finite");
    CV_Check(winSize.width, winSize.width >= 1 && winSize.height >= 1 && winSize.width <= 1000 && winSize.height <= 1000,
             "cornerPositionCRLB: winSize must be 1..1000");
    CV_Check(params.clipLow, std::isfinite(params.clipLow) && std::isfinite(params.clipHigh),
             "cornerPositionCRLB: CornerModelParams::clipLow and clipHigh must be finite");
    CV_Check(params.model, params.model == CORNER_MODEL_EXACT || params.model == CORNER_MODEL_TANH,
             "cornerPositionCRLB: unknown CornerModelParams::model");
    CV_Check(params.pixelQuadrature, params.pixelQuadrature >= 1 && params.pixelQuadrature <= 4,
             "cornerPositionCRLB: CornerModelParams::pixelQuadrature must be 1..4");
    const int shape = params.cornerType == CORNER_TYPE_L ? (int)CORNER_TYPE_L : (int)CORNER_TYPE_X;
    double p[NPARAMS] = {corner.x, corner.y, alpha, beta, sigma, 0, 0, gain, offset, 0, 0, 0, 0};
    CornerModel f;
    if (covariance.needed()) covariance.create(2, 2, CV_64F);
    if (!f.set(params.model, p, params.tanhRho, shape))
    {
        if (covariance.needed()) covariance.getMat().setTo(0);
        return 0;
    }
    PixelQuadrature quad;
    quad.set(params.pixelQuadrature);
    // the unknowns: the paper's 7 (straight edges), + the curvatures, + the planes' slopes
    int idx[NPARAMS] = {P_X, P_Y, P_ALPHA, P_BETA, P_SIGMA, P_GAIN, P_OFFSET, P_CURV_A, P_CURV_B};
    int np = params.curvedEdges ? 9 : 7;
    if (params.illumination == CORNER_LIGHT_PLANES)
        for (int k : {P_OFFSET_U, P_OFFSET_V, P_GAIN_U, P_GAIN_V}) idx[np++] = k;
    // censored levels: both given (the default 0, 0: none)
    const bool censored = params.censorClipped && params.clipLow < params.clipHigh;
    Eigen::MatrixXd F = Eigen::MatrixXd::Zero(np, np);
    Eigen::VectorXd J(np);
    double Jall[NPARAMS];
    for (int v = -winSize.height; v <= winSize.height; v++)
        for (int u = -winSize.width; u <= winSize.width; u++)
        {
            const double mu = modelAt(f, quad, u, v, Jall);
            for (int i = 0; i < np; i++) J[i] = Jall[idx[i]];
            const double w = censored ? censoredInformation((params.clipLow - mu) / noiseSigma, (params.clipHigh - mu) / noiseSigma) : 1.0;
            F += w * (J * J.transpose());
        }
    F /= noiseSigma * noiseSigma;
    const Eigen::MatrixXd Fi = F.inverse();
    const double b = std::sqrt(Fi(0, 0) + Fi(1, 1));
    const bool ok = Fi.allFinite() && std::isfinite(b) && Fi(0, 0) >= 0 && Fi(1, 1) >= 0;
    if (covariance.needed())
    {
        Mat C = covariance.getMat();
        C.at<double>(0, 0) = ok ? Fi(0, 0) : 0; C.at<double>(0, 1) = ok ? Fi(0, 1) : 0;
        C.at<double>(1, 0) = ok ? Fi(1, 0) : 0; C.at<double>(1, 1) = ok ? Fi(1, 1) : 0;
    }
    return ok ? b : 0;
}

} // namespace cv
