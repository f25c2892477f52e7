// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

#ifndef OPENCV_SUBPIX_HPP
#define OPENCV_SUBPIX_HPP

#include <opencv2/core.hpp>

/**
@defgroup subpix Sub-pixel chessboard corner localization by blurred-corner model fitting

This module refines chessboard corners by fitting a physical model of the blurred corner to the
image, as proposed by Yang et al. @cite Yang2018subpix, and goes past the paper with the exact
closed form of the blurred corner, whose fit reaches the Cramér–Rao lower bound.

Coordinates, in every function of the module (corners in and out, the renderers' ground truth,
cameraMatrix's principal point): pixel (i, j) is the unit square centred on the integer point
(i, j) — x along the columns, y along the rows — as in cv::cornerSubPix, cv::findChessboardCorners
and cv::projectPoints. The centre of the top-left pixel is (0, 0), its outer corner (−0.5, −0.5).
(Test: Subpix_Convention.pixel_centres_at_integer_coordinates, on an exact render made without the module.)

A corner is the product of two ideal straight edges through \f$(x_0, y_0)\f$ with inclinations
\f$\alpha\f$ and \f$\beta\f$ (paper Eq. 1–3),
\f[
\chi(\omega, u, v) = (u - x_0)\sin\omega - (v - y_0)\cos\omega, \qquad
C_i(u, v) = \operatorname{sgn}\chi(\alpha, u, v)\,\operatorname{sgn}\chi(\beta, u, v),
\f]
blurred by an isotropic Gaussian point spread function of standard deviation \f$\sigma\f$ and
mapped to gray levels by a gain \f$\lambda\f$ and an offset \f$\kappa\f$ (Eq. 4–5):
\f[
I(u, v) \approx \kappa + \lambda\, (G_\sigma \ast C_i)(u, v).
\f]
The seven parameters \f$(x_0, y_0, \alpha, \beta, \sigma, \lambda, \kappa)\f$ are fitted to the
window around the initial corner by Gauss–Newton iterations with Levenberg–Marquardt damping
(Eq. 7). Two models of the blurred corner \f$C_f = G_\sigma \ast C_i\f$ are available:

- #CORNER_MODEL_EXACT (default): with \f$h = \chi(\alpha)/\sigma\f$, \f$k = \chi(\beta)/\sigma\f$ and
  \f$\rho = \cos(\alpha - \beta)\f$, the blurred corner is exactly
  \f[
  C_f = 1 - 2\Phi(-h) - 2\Phi(-k) + 4\Phi_2(-h, -k; \rho),
  \f]
  where \f$\Phi\f$ is the standard normal CDF and \f$\Phi_2\f$ the bivariate normal CDF with
  correlation \f$\rho\f$ (evaluated by the Drezner–Wesolowsky/Genz quadrature @cite Genz2004).
- #CORNER_MODEL_TANH: the paper's approximation (Eq. 8–9), the product of two blurred edges plus
  the remainder term \f$\Delta\f$, with \f$\operatorname{erf}(x)\f$ replaced by
  \f$\tanh(\rho_t x)\f$.

The fit and its options, one line each; @ref tutorial_subpix_corner_model has their details:
- fit of one window (paper Sec. 3.2–3.3): initial values, coarse stage, final step, model check
  (#CORNER_MODEL_MISMATCH), corner type (#CornerType), gradient fallback (#CORNER_GRADIENT), see
  @ref tutorial_subpix_corner_model_fit "How the fit works";
- pixel integration: folded into \f$\sigma\f$, or Gauss–Legendre quadrature (CornerModelParams::pixelQuadrature);
- Known lens: the fit in the pinhole view where the edges are straight (CornerModelParams::cameraMatrix);
- Uneven light: offset and gain planes, freed where the window shows them (CornerModelParams::illumination);
- Clipped pixels: censored observations, a Tobit likelihood (CornerModelParams::censorClipped);
- Neighbouring corners: the call's other corners bound a window to its cell (CornerModelParams::neighbourCells);
- Marker outlines: the four edges of a quadrilateral fitted whole (cornerSubPixQuad()).
*/

namespace cv
{

//! @addtogroup subpix
//! @{

//! Model of the blurred corner fitted by cornerSubPixModelEx().
enum CornerModelType
{
    CORNER_MODEL_TANH  = 0, //!< the paper's approximation: erf replaced by tanh, plus the remainder term (Eq. 8–9)
    CORNER_MODEL_EXACT = 1  //!< exact blurred corner (bivariate normal CDF); reaches the Cramér–Rao bound
};

/** @brief Per-corner status reported by cornerSubPixModelEx().

Values below #CORNER_FAILED mean the corner was refined (its position was updated). Values from
#CORNER_FAILED on mean the corner could not be refined: its input position is kept unchanged.
*/
enum CornerStatus
{
    /** Converged: either the coarse stage's last step moved the corner by less than max(criteria.epsilon, 0.005 px)
    (or the steps shrank fast enough) and the final step was taken (see @ref tutorial_subpix_corner_model_fit), or
    the last Levenberg–Marquardt step moved it by less than criteria.epsilon. */
    CORNER_CONVERGED    = 0,  //!< converged, and the model explains the window (see #CORNER_MODEL_MISMATCH)
    CORNER_MAX_ITER     = 1,  //!< refined, but criteria.maxCount iterations were reached before convergence
    CORNER_CLIPPED      = 2,  //!< refined from a window clipped by the image border (fewer pixels)
    CORNER_GRADIENT     = 3,  //!< refined by the gradient method of cv::cornerSubPix: no corner model explains the window, or its contrast is below what a model fit needs (CornerModelParams::gradientFallback)
    CORNER_FAILED       = 16, //!< first failure code; corners with status >= CORNER_FAILED keep their input position
    CORNER_DIVERGED     = 16, //!< the fit moved farther than the window allows (CornerModelParams::maxShift)
    CORNER_LOW_CONTRAST = 17, //!< flat patch or gain below CornerModelParams::minContrast / minSNR, and the gradient fallback was off or found no corner
    CORNER_DEGENERATE   = 18, //!< no two distinct edge directions (single edge, shear outside ~26°..154°), and no gradient corner either
    CORNER_OUTSIDE      = 19, //!< corner not finite, outside the image, or too little of its window inside
    CORNER_MODEL_MISMATCH = 20 //!< no corner model explains the window (residual well above the window's own noise level, blur below the pixel's, or the corner at the maxShift boundary) and the gradient fallback was off or failed
};

/** @brief Kind of corner fitted (CornerModelParams::cornerType, result column #CORNER_COL_TYPE).

The X-corner is the saddle where four squares of a chessboard meet,
\f$C_i = \operatorname{sgn}\chi(\alpha)\operatorname{sgn}\chi(\beta)\f$; the L-corner is the corner
of a single square, marker or polygon: the wedge \f$\chi(\alpha) > 0, \chi(\beta) > 0\f$ on a
ground of another level, \f$C_i = 2\,[\chi(\alpha) > 0 \wedge \chi(\beta) > 0] - 1\f$. Blurred,
\f[
C_f^L = 2\Phi_2(h, k; \rho) - 1 = 1 - 2\Phi(-h) - 2\Phi(-k) + 2\Phi_2(-h, -k; \rho),
\f]
the X-corner's expression with half the weight on \f$\Phi_2\f$ (always the exact form).
*/
enum CornerType
{
    CORNER_TYPE_AUTO     = -1, //!< parameter only: fit the type the window's gray levels suggest, the other one too when it does not explain the window
    CORNER_TYPE_X        = 0,  //!< X-corner (chessboard saddle)
    CORNER_TYPE_L        = 1,  //!< L-corner (wedge: a square's, marker's or polygon's corner)
    CORNER_TYPE_GRADIENT = 2   //!< result only: refined by the gradient method of cv::cornerSubPix (#CORNER_GRADIENT)
};

/** @brief Columns of the per-corner result matrix written by cornerSubPixModelEx().

The result is an N×#CORNER_RESULT_COLS matrix of type CV_64FC1, one row per corner. For a failed
corner (status >= #CORNER_FAILED) and for a corner refined by the gradient fallback
(#CORNER_GRADIENT) every model column is 0 and the RMSE is -1; status, iterations, type, noise
and (for #CORNER_GRADIENT) shift are filled. Angles are in radians. For an X-corner they are
canonicalised to \f$0 \le \alpha < \pi\f$, \f$\alpha < \beta < \alpha + \pi\f$ and
\f$\lambda > 0\f$ (the quadrant between the edges, counter-clockwise from \f$\alpha\f$ to
\f$\beta\f$ in image coordinates, is the bright one). For an L-corner the wedge is
\f$\chi(\alpha) > 0, \chi(\beta) > 0\f$ with both angles in \f$[0, 2\pi)\f$, and the sign of
\f$\lambda\f$ tells whether it is bright (> 0) or dark (< 0).
*/
enum CornerResultColumn
{
    CORNER_COL_STATUS     = 0,  //!< #CornerStatus
    CORNER_COL_RMSE       = 1,  //!< fit RMSE of paper Eq. 11: \f$\sqrt{\sum\varepsilon^2 / N}\f$ over the N pixels fitted (gray levels)
    CORNER_COL_SIGMA      = 2,  //!< fitted blur \f$\sigma\f$ (px); includes the pixel box unless pixelQuadrature > 1
    CORNER_COL_ALPHA      = 3,  //!< edge inclination \f$\alpha\f$ (rad)
    CORNER_COL_BETA       = 4,  //!< edge inclination \f$\beta\f$ (rad)
    CORNER_COL_GAIN       = 5,  //!< gain \f$\lambda\f$: half the bright-dark difference (gray levels)
    CORNER_COL_OFFSET     = 6,  //!< offset \f$\kappa\f$: mean of bright and dark levels (gray levels)
    CORNER_COL_ITERATIONS = 7,  //!< Gauss–Newton iterations (Jacobian evaluations) used
    CORNER_COL_COV_XX     = 8,  //!< covariance of the corner position \f$\hat\sigma^2 (J^TJ)^{-1}\f$, plus, with CornerModelParams::correlatedNoise (noise correlated by JPEG, demosaicing, sharpening), the sandwich's term \f$(J^TJ)^{-1} J^T (\hat\Sigma - \hat\sigma^2 I) J (J^TJ)^{-1}\f$ with \f$\hat\Sigma\f$ the noise's autocovariance at lags within 4 px, times 1 + the estimate's relative sampling variance; xx (px²)
    CORNER_COL_COV_XY     = 9,  //!< covariance, xy (px²)
    CORNER_COL_COV_YY     = 10, //!< covariance, yy (px²)
    CORNER_COL_SHIFT      = 11, //!< distance between the input and the refined corner (px)
    CORNER_COL_CURV_A     = 12, //!< curvature \f$c_\alpha\f$ of edge alpha (1/px; 0 unless CornerModelParams::curvedEdges)
    CORNER_COL_CURV_B     = 13, //!< curvature \f$c_\beta\f$ of edge beta
    CORNER_COL_TYPE       = 14, //!< #CornerType fitted (#CORNER_TYPE_X, #CORNER_TYPE_L, or #CORNER_TYPE_GRADIENT for the fallback); -1 when nothing was fitted
    CORNER_COL_NOISE      = 15, //!< noise level \f$\hat\sigma_n\f$ the window itself shows (gray levels; robust high-pass estimate), 0 when it was not needed: the model check compares the RMSE with it
    CORNER_COL_OFFSET_U   = 16, //!< slope \f$\kappa_u\f$ of the offset plane along x (gray levels per px; 0 unless the fit freed the illumination planes, see #CornerIllumination)
    CORNER_COL_OFFSET_V   = 17, //!< slope \f$\kappa_v\f$ of the offset plane along y
    CORNER_COL_GAIN_U     = 18, //!< slope \f$\lambda_u\f$ of the gain plane along x (gray levels per px)
    CORNER_COL_GAIN_V     = 19, //!< slope \f$\lambda_v\f$ of the gain plane along y
    CORNER_RESULT_COLS    = 20  //!< number of columns
};

/** @brief Uneven light across the window (CornerModelParams::illumination).

The model's gray level becomes \f$(\kappa + \kappa_u u + \kappa_v v) + (\lambda + \lambda_u u +
\lambda_v v)\,C_f(u, v)\f$ (u, v: pixel offsets from the window centre): an offset plane (an additive
ramp: stray light, a lamp on the board) and a gain plane (a multiplicative falloff: vignetting, an
oblique light). Freeing the four slopes costs accuracy where the light is even (a ramp through an
X-corner is partly confounded with its position: the Cramér–Rao bound of a 31×31 window at
\f$\sigma\f$ = 1.5 px rises by 16 % with the offset plane free, 29 % with both), so the default
frees each plane only where the window shows it. */
enum CornerIllumination
{
    CORNER_LIGHT_UNIFORM = 0, //!< the paper's model: constant offset and gain (Eq. 1)
    /** Score test (\f$\chi^2_2\f$ at p = 0.01): the offset plane is freed where it lowers the cost
    significantly, then the gain plane where it lowers it further, in windows of at least 17×17 pixels
    (winSize 8) without a lens (CornerModelParams::cameraMatrix). */
    CORNER_LIGHT_AUTO    = 1, //!< free each plane only where the window shows it; else as #CORNER_LIGHT_UNIFORM
    CORNER_LIGHT_PLANES  = 2  //!< both planes always free (13 parameters with curved edges)
};

/** @brief Options of cornerSubPixModelEx(). The defaults are those used by cornerSubPixModel().
*/
struct CV_EXPORTS_W_SIMPLE CornerModelParams
{
    CV_WRAP CornerModelParams()
        : model(CORNER_MODEL_EXACT), initialSigma(0.0), tanhRho(1.203), pixelQuadrature(1),
          lmDamping(1e-3), lmMaxRejects(12), maxShift(0.0), minContrast(0.0), minSNR(1.0),
          curvedEdges(false), useThreads(true), cornerType(CORNER_TYPE_AUTO), gradientFallback(true), fisheye(false),
          illumination(CORNER_LIGHT_AUTO), censorClipped(true), clipLow(0.0), clipHigh(0.0),
          neighbourCells(true), correlatedNoise(false)
    {}
    CV_PROP_RW int    model;           //!< #CornerModelType
    CV_PROP_RW double initialSigma;    //!< starting blur \f$\sigma\f$ (px); <= 0: estimated from the window's gradient profile (paper: 1)
    CV_PROP_RW double tanhRho;         //!< \f$\rho_t\f$ of the tanh model, \f$\operatorname{erf}(x)\approx\tanh(\rho_t x)\f$; 1.203 minimises the largest error (0.019)
    CV_PROP_RW int    pixelQuadrature; //!< 1: model sampled at pixel centres (pixel box folded into σ); n = 2..4: n×n Gauss–Legendre points over the pixel
    CV_PROP_RW double lmDamping;       //!< initial Levenberg–Marquardt damping, relative to diag(JᵀJ)
    CV_PROP_RW int    lmMaxRejects;    //!< rejected (cost-increasing) steps allowed in a row before the fit stops
    CV_PROP_RW double maxShift;        //!< largest allowed distance from the input corner (px); <= 0: half the smaller side of winSize, at least 2 (and for the gradient fallback cv::cornerSubPix's own limit)
    CV_PROP_RW double minContrast;     //!< smallest gain λ accepted (image units); <= 0: 1% of the range of integer depths, 0 for float images
    CV_PROP_RW double minSNR;          //!< smallest ratio λ / σ̂ (gain over residual noise) accepted
    CV_PROP_RW bool   curvedEdges;     //!< exact model only: also fit each edge as a parabola \f$\chi + c\,t^2\f$ through the corner (9 parameters, for strong lens distortion), kept when it lowers the cost significantly (\f$\chi^2_2\f$, p = 0.001)
    CV_PROP_RW bool   useThreads;      //!< refine the corners in parallel (cv::parallel_for_); results do not depend on it
    CV_PROP_RW int    cornerType;      //!< #CornerType to fit: #CORNER_TYPE_AUTO (X or L per corner), #CORNER_TYPE_X or #CORNER_TYPE_L
    CV_PROP_RW bool   gradientFallback; //!< refine the corners no model explains, or of too low a contrast for a fit, by the gradient method of cv::cornerSubPix (#CORNER_GRADIENT); false: keep them (#CORNER_MODEL_MISMATCH, #CORNER_LOW_CONTRAST)
    /** The calibrated lens, for corners whose edges the lens distortion bends (see @ref tutorial_subpix_corner_model_lens):
    the 3×3 camera matrix of the image the corners are in. Empty (the default): no lens, the
    edges are fitted straight in the image. */
    CV_PROP_RW Mat    cameraMatrix;
    CV_PROP_RW Mat    distCoeffs;      //!< with cameraMatrix: the distortion of cv::projectPoints (k1, k2, p1, p2[, k3[, k4, k5, k6[, s1..s4[, τx, τy]]]]; 4, 5, 8, 12 or 14 values, the tilt τx = τy = 0: no tilted sensor) or, when fisheye, cv::fisheye's k1..k4
    CV_PROP_RW bool   fisheye;         //!< distCoeffs are cv::fisheye's (equidistant model, fields up to and beyond 180°)
    CV_PROP_RW int    illumination;    //!< #CornerIllumination: which illumination planes the fit may free
    CV_PROP_RW bool   censorClipped;   //!< pixels at the clipping levels are censored observations (a Tobit likelihood: an overexposed square's true level is only known to be beyond the level)
    CV_PROP_RW double clipLow;         //!< with censorClipped: pixels <= clipLow or >= clipHigh are censored; clipLow = clipHigh = 0 (default): the depth's limits, 0 and 255 for 8U, 0 and 65535 for 16U, none for float images
    CV_PROP_RW double clipHigh;        //!< see clipLow
    CV_PROP_RW bool   neighbourCells;  //!< the other corners of the call on a corner's fitted edges bound its window (see @ref tutorial_subpix_corner_model_neighbours); false: every window is fitted whole
    CV_PROP_RW bool   correlatedNoise; //!< the noise may be correlated between neighbouring pixels (JPEG, demosaicing, sharpening): its autocovariance at lags within 4 px (those within 2 px each with its own covariance, those beyond with one per ring of max norm 3 and 4: JPEG correlates the noise across its 8x8 blocks) is estimated from the fit's residual without the fit's bias (the residual is the noise less its projection on the model); the covariance columns add its sandwich term, times 1 + the estimate's relative sampling variance and with the noise's low-frequency density floored at one standard deviation of the estimate (the pixels within 2 noise sigmas of a censored level are left out of it: their readings are truncated), and CORNER_LIGHT_AUTO's score test for the illumination planes counts in units of its low-frequency density rather than the pixels' variance (correlated noise looks like uneven light to a test that takes it as white; doc/results/coverage.md); it costs two such estimates per fit (doc/results/speed.md); false (default): \f$\hat\sigma^2 (J^TJ)^{-1}\f$ and the test, the noise taken as white
};

/** @brief Refines corner locations by fitting a blurred-corner model; a drop-in for cv::cornerSubPix.

Same arguments and the same meaning as cv::cornerSubPix @cite Yang2018subpix. Each corner is refined
independently from the pixels of the window centred at its rounded input position, with the
default CornerModelParams (exact model). A corner that cannot be refined keeps its input position;
use cornerSubPixModelEx() to get the reason and the fit quality.

@param image Input single-channel or 3/4-channel (BGR/BGRA, converted to gray with the
cv::COLOR_BGR2GRAY weights) image of depth CV_8U, CV_16U, CV_32F or CV_64F.
@param corners Initial coordinates of the corners, refined in place: std::vector<Point2f> or an
N×1 / 1×N matrix of type CV_32FC2 or CV_64FC2.
@param winSize Half of the side length of the search window: the window is
(winSize.width*2+1)×(winSize.height*2+1). Both sides must be at least 2.
@param zeroZone Half of the size of a dead region in the middle of the window whose pixels are
left out of the fit; (-1,-1) means there is no such region.
@param criteria Iteration stop: at most criteria.maxCount Gauss–Newton iterations (100 when the
COUNT flag is not set), stopping when the corner moves by less than criteria.epsilon in one step
(the coarse stage stops at max(criteria.epsilon, 0.005 px), then one step on all pixels follows;
see @ref tutorial_subpix_corner_model_fit for windows up to 15×15).
 */
CV_EXPORTS_W void cornerSubPixModel(InputArray image, InputOutputArray corners, Size winSize,
                                    Size zeroZone, TermCriteria criteria);

/** @brief Refines corner locations by blurred-corner model fitting and reports per-corner quality.

As cornerSubPixModel(), with options and with one row of results per corner (see
#CornerResultColumn): status, the fit RMSE of paper Eq. 11, the fitted \f$\sigma, \alpha, \beta,
\lambda, \kappa\f$, the number of iterations and the 2×2 covariance of the corner position
\f$\hat\sigma^2 (J^TJ)^{-1}\f$ with \f$\hat\sigma^2 = \sum\varepsilon^2/(N-p)\f$ (p: the parameters fitted, 7 for straight edges and even light).

@param image See cornerSubPixModel().
@param corners See cornerSubPixModel(); corners with status >= #CORNER_FAILED are left unchanged.
@param winSize See cornerSubPixModel().
@param zeroZone See cornerSubPixModel().
@param criteria See cornerSubPixModel().
@param results Output N×#CORNER_RESULT_COLS matrix of type CV_64FC1.
@param params Model and solver options.
 */
CV_EXPORTS_W void cornerSubPixModelEx(InputArray image, InputOutputArray corners, Size winSize,
                                      Size zeroZone, TermCriteria criteria, OutputArray results,
                                      const CornerModelParams& params = CornerModelParams());

/** @brief Refines the four corners of quadrilaterals with straight edges (the outline of an ArUco or
AprilTag marker, a square) by fitting their four blurred edges whole.

A window around one corner sees only the first pixels of its two edges; the corners of a
quadrilateral are the intersections of its edges, and each edge is seen over its whole length.
For each quadrilateral the model is the blurred boundary of a region of one gray level against its
surround: at a pixel p within halfWidth of edge e (from corner e to corner e + 1) and farther than
\f$3\sigma + 1\f$ px from the other three edges' lines,
\f[
I(p) = \kappa_e + \lambda_e \left(2\Phi(s_e(p)/\sigma) - 1\right),
\f]
\f$s_e\f$ the signed distance of p to the edge's line (> 0 inside), \f$\Phi\f$ the standard normal
CDF, \f$\sigma\f$ the blur (the pixel box included), and an offset \f$\kappa_e\f$ and gain
\f$\lambda_e\f$ per edge (light that changes along the target). The 8 corner coordinates, the blur
and the 8 levels are fitted by Levenberg–Marquardt (the module's driver) to those pixels, twice:
on the band of the input corners (blur 1.5 px), then on the band of the first fit. The same model
check as cornerSubPixModelEx()'s decides the status (the blur between 0.2 px and halfWidth, every
edge of the same polarity and within the band's gray levels, no corner at the shift limit, the RMSE
within the band's own noise level or below 20 % of the contrast); a failure keeps the input corners.

The edges must be straight in the image (no lens distortion, or an undistorted image) and the
band must hold only the edge: for a marker, halfWidth below the width of its black border
cell (the bits inside would enter the band), and each side at least \f$2(3\sigma + 1)\f$ plus a few
pixels long.

@param image Input single-channel or 3/4-channel (BGR/BGRA) image of depth CV_8U, CV_16U, CV_32F or CV_64F.
@param corners 4·M points, each four consecutive ones the corners of one convex quadrilateral in
order (either direction), as cv::aruco::detectMarkers returns a marker's; refined in place:
std::vector<Point2f> or an N×1 / 1×N matrix of type CV_32FC2 or CV_64FC2.
@param halfWidth Pixels within this distance of an edge (px, on either side) are fitted; at least 2.
@param criteria At most criteria.maxCount iterations per round (100 when the COUNT flag is not set),
stopping when no corner moves by more than criteria.epsilon in one step.
@param results Optional output 4M×#CORNER_RESULT_COLS CV_64FC1 matrix, a row per corner as for
cornerSubPixModelEx(): the quadrilateral's status, RMSE, blur and iterations; the corner's edge
inclinations (the L-corner convention, #CORNER_TYPE_L), the mean gain and offset of its two edges,
its position covariance from the joint fit, its shift. The status: #CORNER_CONVERGED or #CORNER_MAX_ITER
(refined); #CORNER_OUTSIDE (a corner not finite, or too little of the band in the image),
#CORNER_DEGENERATE (not a strictly convex quadrilateral, or too small for its band), #CORNER_DIVERGED
(the steps kept leaving the shift limit), #CORNER_LOW_CONTRAST (the band's half range or an edge's gain below minContrast) or
#CORNER_MODEL_MISMATCH (the model check above): the four input corners kept.
@param params Used: initialSigma (the first round's blur), lmDamping, lmMaxRejects, maxShift (<= 0:
halfWidth, at least 2 px), minContrast, censorClipped with clipLow / clipHigh (the band's pixels at the
clipping levels are censored observations, as in the corner fit: an overexposed ground otherwise
moves the lines toward the dark side), useThreads (the quadrilaterals in parallel).
 */
CV_EXPORTS_W void cornerSubPixQuad(InputArray image, InputOutputArray corners, int halfWidth, TermCriteria criteria,
                                   OutputArray results = noArray(), const CornerModelParams& params = CornerModelParams());

/** @brief Cramér–Rao lower bound of the corner position for the model that cornerSubPixModelEx() fits.

The Fisher information of the model (the blurred corner of Eq. 1–10, the exact one or the tanh
approximation as params.model says; an X-corner, or an L-corner when params.cornerType is
#CORNER_TYPE_L) over the \f$(2\,\mathrm{winSize.width} + 1) \times (2\,\mathrm{winSize.height} + 1)\f$
pixels of a window centred on the pixel nearest to the corner, for white Gaussian noise:
\f[
F = \frac{1}{\sigma_n^2} \sum_{\text{pixels}} \nabla_\theta I \, \nabla_\theta I^T, \qquad
\mathrm{CRLB} = \sqrt{(F^{-1})_{xx} + (F^{-1})_{yy}},
\f]
the RMS radial error an unbiased estimator cannot go below, with all the parameters the fit frees
unknown: the seven of Eq. 1 (position, the two edge inclinations, blur, gain, offset), the two
edge curvatures when params.curvedEdges (at curvature 0), the four slopes of the illumination
planes when params.illumination is #CORNER_LIGHT_PLANES (at slope 0). Each pixel's value is
the model's average over the pixel by params.pixelQuadrature × params.pixelQuadrature
Gauss–Legendre points (1: at the pixel centre). For 8-bit images add the quantisation's variance,
\f$\sigma_n^2 = \sigma^2 + 1/12\f$.

Clipped data (params.censorClipped with params.clipLow < params.clipHigh; the default 0, 0 is
none): a pixel's true level is only known to be below clipLow or above clipHigh once beyond
them, as for the censored fit (\cite Tobin1958). Its term in \f$F\f$ is weighted by the Fisher
information of a doubly censored normal observation of mean \f$\mu\f$ (the model's level),
\f$\Phi(z_b) - \Phi(z_a) - z_b\varphi(z_b) + z_a\varphi(z_a) + \varphi(z_b)^2/(1 - \Phi(z_b)) +
\varphi(z_a)^2/\Phi(z_a)\f$ with \f$z_a = (\mathrm{clipLow} - \mu)/\sigma_n\f$,
\f$z_b = (\mathrm{clipHigh} - \mu)/\sigma_n\f$: 1 far inside the range, 0 far beyond it. The levels
are the true ones where the reading saturates: for 8-bit images read at 0 and 255 after rounding,
0.5 and 254.5. Pass the gain and offset of the unclipped levels (a bright level past 255).

@param corner Corner position relative to the centre of the window's central pixel (px, each
coordinate within ±0.5 for the window cornerSubPixModel would use).
@param alpha, beta Edge inclinations (rad), as in the result columns #CORNER_COL_ALPHA, #CORNER_COL_BETA.
@param sigma Blur \f$\sigma\f$ (px, > 0).
@param gain Gain \f$\lambda\f$ (half the contrast; its sign picks the bright quadrants).
@param offset Offset \f$\kappa\f$ (mean gray level).
@param noiseSigma Noise standard deviation \f$\sigma_n\f$ (gray levels, > 0).
@param winSize Half size of the window, as in cornerSubPix().
@param params Model, corner type, free parameters, pixel integration and censoring levels (other fields unused).
@param covariance Optional output: the 2×2 CV_64F position block of \f$F^{-1}\f$ (px²).
@return The bound (px), or 0 when the model is degenerate there (edges within the model's
smallest shear, or a singular Fisher information).
 */
CV_EXPORTS_W double cornerPositionCRLB(Point2d corner, double alpha, double beta, double sigma, double gain, double offset,
                                       double noiseSigma, Size winSize, const CornerModelParams& params = CornerModelParams(),
                                       OutputArray covariance = noArray());

//! How cornerWeights() turns per-corner fit results into weights.
enum CornerWeightMethod
{
    CORNER_WEIGHTS_BOXPLOT     = 0, //!< paper Eq. 12: 1 when the fit RMSE lies inside the boxplot fences, else 0
    CORNER_WEIGHTS_INFORMATION = 1  //!< boxplot, times \f$1/\hat\sigma_i\f$ with \f$\hat\sigma_i^2\f$ = half the trace of the position covariance, normalised to median 1
};

/** @brief Self-check of the corner fits (paper Eq. 11–12): one weight per corner for solvePnPWeighted().

With the quartiles \f$Q_1, Q_3\f$ of the fit RMSE \f$E_i\f$ over the corners of one view,
\f[
w_i = \begin{cases} 1 & E_i \in [Q_1 - k\,(Q_3 - Q_1),\; Q_3 + k\,(Q_3 - Q_1)] \\ 0 & \text{otherwise} \end{cases}
\f]
(k = whisker; k = 1.5 gives the paper's \f$[2.5Q_1 - 1.5Q_3, 2.5Q_3 - 1.5Q_1]\f$). Quartiles are
computed by linear interpolation between order statistics (Hyndman–Fan type 7, numpy's default)
over the corners that were refined by a model fit. Corners whose status is \f$\ge\f$ #CORNER_FAILED
or #CORNER_GRADIENT (no model explains their window, so they have no fit RMSE) get 0.

@param results Either the N×#CORNER_RESULT_COLS matrix of cornerSubPixModelEx() (status, RMSE and
covariance are used) or N fit RMSE values (a vector or an N×1 / 1×N matrix, all treated as refined).
@param weights Output N×1 CV_64F weights.
@param method #CornerWeightMethod (#CORNER_WEIGHTS_INFORMATION needs the full result matrix).
@param whisker Fence factor k (> 0).
 */
CV_EXPORTS_W void cornerWeights(InputArray results, OutputArray weights, int method = CORNER_WEIGHTS_BOXPLOT,
                                double whisker = 1.5);

/** @brief Pose from weighted 3D–2D correspondences minimising the object-space collinearity error
(paper Eq. 13–15, Lu–Hager–Mjolsness @cite Lu2000).

Minimises, over the rotation (Rodrigues vector r) and translation t,
\f[
\sum_i \left\| w_i \left(V_i - I\right)\left(R(r)\, q_i + t\right) \right\|^2, \qquad
V_i = \frac{n_i n_i^T}{n_i^T n_i}, \quad n_i = (x_i, y_i, 1)^T,
\f]
where \f$(x_i, y_i)\f$ are the image points undistorted and normalised by cv::undistortPoints (as
the paper requires): the weight multiplies the residual, so the cost weighs by \f$w_i^2\f$. When
weights are 2×2 image-point covariances \f$\Sigma_i\f$ (pixels²), the residual is expressed in
a basis of the plane orthogonal to \f$n_i\f$ and whitened by its predicted covariance
\f$s_i^2 B_i M \Sigma^{n}_i M^T B_i^T\f$ (\f$s_i\f$ the point's distance along the ray,
\f$\Sigma^{n}_i\f$ the covariance in normalised coordinates), a maximum-likelihood form beyond
the paper. Without useExtrinsicGuess the initial pose comes from cv::solvePnP on the points of
non-zero weight (SOLVEPNP_IPPE for a planar target, SOLVEPNP_SQPNP otherwise), then
Levenberg–Marquardt refines it.

@param objectPoints N 3D points (vector<Point3f/3d>, N×3 or N×1 3-channel, float or double).
@param imagePoints N image points (vector<Point2f/2d>, N×2 or N×1 2-channel, float or double).
@param cameraMatrix 3×3 camera matrix.
@param distCoeffs Distortion coefficients as in cv::undistortPoints, or empty.
@param weights Empty (all 1), N non-negative scalars, or N 2×2 covariances (an N×4 matrix, row-major
entries, or N×2×2 as N×1 4-channel), all finite.
@param rvec Output (and, with useExtrinsicGuess, input) Rodrigues rotation vector.
@param tvec Output (and input) translation vector.
@param useExtrinsicGuess Start from rvec, tvec.
@param criteria Stop after criteria.maxCount iterations or when the parameter step is below criteria.epsilon.
@return false, with rvec/tvec untouched, when fewer than 4 points (3 for a non-planar target) have
non-zero weight, the object points are degenerate (collinear), or no finite pose was found.
 */
CV_EXPORTS_W bool solvePnPWeighted(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                                   InputArray distCoeffs, InputArray weights, OutputArray rvec, OutputArray tvec,
                                   bool useExtrinsicGuess = false,
                                   TermCriteria criteria = TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-12));

/** @brief solvePnPWeighted() with the covariance of the pose it returns.

The covariance of \f$(r, t)\f$ (rvec, tvec) to first order: the inverse of the information
\f$J^T W J\f$ of the weighted residual at the pose, with \f$J\f$ its Jacobian in a rotation
perturbation \f$\omega\f$ (\f$R \leftarrow \exp([\omega]_\times) R\f$) and \f$t\f$, mapped to
the Rodrigues vector by \f$\partial r / \partial \omega = J_l^{-1}(r)\f$, the inverse left
Jacobian of SO(3). With m points of non-zero weight the residual has \f$2m - 6\f$ degrees of
freedom and varianceFactor is its cost over them, \f$\hat s^2 = \chi^2 / (2m - 6)\f$:
- weights 2×2 image covariances (those of cornerSubPixModelEx(), columns #CORNER_COL_COV_XX..YY):
  \f$\chi^2\f$ is the whitened residual, about \f$2m - 6\f$ when the covariances are right; the
  covariance is \f$(J^T W J)^{-1}\f$, multiplied by \f$\hat s^2\f$ only where \f$\chi^2\f$ lies
  beyond its 99 % point (the residual shows the image covariances to be too small);
- scalar weights or none (they set no scale): always \f$\hat s^2 (J^T W J)^{-1}\f$.

cv::solvePnP returns no covariance; this is the estimate users form from cv::projectPoints'
Jacobian, here in the weighted problem that was solved and with the image covariances' scale.

@param objectPoints, imagePoints, cameraMatrix, distCoeffs, weights, rvec, tvec, useExtrinsicGuess, criteria
As solvePnPWeighted().
@param covariance Output 6×6 CV_64F covariance of (rvec, tvec), in their units (rad, the object
points' unit).
@param varianceFactor Output \f$\hat s^2\f$ (dimensionless with covariances; with scalar weights
the variance of a unit-weight residual in the object points' unit, squared).
@return false, with every output untouched, as solvePnPWeighted(), and when fewer than 4 points
have non-zero weight or the information matrix is singular.
 */
CV_EXPORTS_W bool solvePnPWeightedEx(InputArray objectPoints, InputArray imagePoints, InputArray cameraMatrix,
                                     InputArray distCoeffs, InputArray weights, OutputArray rvec, OutputArray tvec,
                                     OutputArray covariance, CV_OUT double& varianceFactor, bool useExtrinsicGuess = false,
                                     TermCriteria criteria = TermCriteria(TermCriteria::COUNT + TermCriteria::EPS, 100, 1e-12));

/** @brief Renders a chessboard seen by a pinhole camera with lens distortion: the exact synthetic
images used by the module's tests, benchmarks and samples.

The board lies in the plane Z = 0 of its frame: square (i, j) covers
\f$[i s, (i+1) s] \times [j s, (j+1) s]\f$ with \f$s\f$ = squareSize, it is dark when i + j is
even, and everything outside the board is bright. Its inner corners are the points
\f$(i s, j s, 0)\f$, i = 1..boardSquares.width-1, j = 1..boardSquares.height-1; the corners of
its outline are L-corners (a 1×1 board is one dark square, four L-corners). The image is
sampled on a grid of supersample×supersample points per pixel (each point mapped to the board
through the inverse of the lens distortion and the camera pose), blurred by a Gaussian point
spread function of standard deviation psfSigma pixels, and integrated over each pixel's area.
The samples are points, so an edge exactly parallel to the pixel grid is placed to within
1/(2·supersample) px; at any other orientation this averages out along the edge.

@param image Output CV_32FC1 image of size roi.size(): pixels roi of the full image, no noise.
@param roi Pixels of the full image to render (x, y is the top-left pixel).
@param cameraMatrix 3×3 camera matrix.
@param distCoeffs Distortion coefficients as in cv::projectPoints (k1, k2, p1, p2[, k3[, k4, k5, k6[, s1, s2,
s3, s4[, τx, τy]]]]: 4, 5, 8, 12 or 14 values, τx = τy = 0: no tilted sensor), or empty; when fisheye, the 4 of cv::fisheye.
@param rvec Rotation (Rodrigues vector) from board to camera frame.
@param tvec Translation from board to camera frame.
@param boardSquares Number of squares along x and y (at least 1).
@param squareSize Side of a square, in the units of tvec.
@param gMin Gray level of the dark squares.
@param gMax Gray level of the bright squares and of the surroundings.
@param psfSigma Standard deviation of the Gaussian PSF (px); 0 for none.
@param supersample Samples per pixel along each axis (1..32).
@param fisheye distCoeffs are cv::fisheye's k1..k4 (\f$\theta_d = \theta(1 + k_1\theta^2 + \dots + k_4\theta^8)\f$,
fields beyond 180° included).
 */
CV_EXPORTS_W void renderChessboard(OutputArray image, Rect roi, InputArray cameraMatrix,
                                   InputArray distCoeffs, InputArray rvec, InputArray tvec,
                                   Size boardSquares, double squareSize, double gMin, double gMax,
                                   double psfSigma, int supersample = 8, bool fisheye = false);

/** @brief Renders any planar target made of square cells (ArUco markers, ChArUco boards, a
chessboard) seen by a pinhole camera with lens distortion, exactly as renderChessboard() does.

The cell (i, j) of the pattern covers \f$[i s, (i+1) s] \times [j s, (j+1) s]\f$ of the plane Z = 0
of the target's frame (s = cellSize; i the column, j the row of the pattern) and is dark (gMin)
where the pattern is below 128, bright (gMax) elsewhere; the plane outside the pattern is bright.
A marker image drawn with one pixel per bit (cv::aruco::drawMarker with sidePixels = bits + 2, or a
ChArUco board drawn at an integer number of pixels per bit) is such a pattern, so every corner of
it has an exact position: the cell-grid point \f$(i s, j s, 0)\f$ projected with the same camera.

@param image Output CV_32FC1 image of size roi.size(), no noise.
@param roi See renderChessboard().
@param cameraMatrix See renderChessboard().
@param distCoeffs See renderChessboard().
@param rvec Rotation (Rodrigues vector) from the target's frame to the camera frame.
@param tvec Translation from the target's frame to the camera frame.
@param pattern CV_8UC1 matrix of the cells (row j, column i).
@param cellSize Side of a cell, in the units of tvec.
@param gMin Gray level of the dark cells.
@param gMax Gray level of the bright cells and of the surroundings.
@param psfSigma See renderChessboard().
@param supersample See renderChessboard().
@param fisheye See renderChessboard().
 */
CV_EXPORTS_W void renderPlanarTarget(OutputArray image, Rect roi, InputArray cameraMatrix, InputArray distCoeffs,
                                     InputArray rvec, InputArray tvec, InputArray pattern, double cellSize,
                                     double gMin, double gMax, double psfSigma, int supersample = 8,
                                     bool fisheye = false);

/** @brief Inner corners of the board rendered by renderChessboard(), projected with the same camera
model: the exact ground truth of the synthetic images.

@param corners Output (boardSquares.width-1)*(boardSquares.height-1) corners, CV_64FC2, row by row
(x fastest), in the order of cv::findChessboardCorners for a board of that pattern size.
@param cameraMatrix See renderChessboard() (the skew element K(0,1) is honoured).
@param distCoeffs See renderChessboard().
@param rvec See renderChessboard().
@param tvec See renderChessboard().
@param boardSquares See renderChessboard().
@param squareSize See renderChessboard().
@param fisheye See renderChessboard().
 */
CV_EXPORTS_W void projectChessboardCorners(OutputArray corners, InputArray cameraMatrix, InputArray distCoeffs,
                                           InputArray rvec, InputArray tvec, Size boardSquares, double squareSize,
                                           bool fisheye = false);

//! @}

} // namespace cv

#endif // OPENCV_SUBPIX_HPP
