// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// The cell of a corner among the other corners of the call (CornerCell): the input corners in
// buckets (CornerIndex), and the half-planes beyond the lines through the neighbours that lie on
// the corner's edges (cornerCell).
#include "precomp.hpp"
#include "corner_fit.hpp"

namespace cv { namespace subpix {

namespace {

//! a point is on an edge when its distance across the edge is below this share of its distance
//! along it (tan 12 degrees: neighbours given 1 px off at 12 px, the corner's own edge 1 degree off)
constexpr double kCellAlignment = 0.21;
//! points nearer than this (px) are the corner itself (a duplicate), not a neighbour
constexpr double kMinNeighbourDistance = 2.0;
//! the cell ends this many blurs before a neighbour's line (its edge's tail: 0.13 % of the contrast)
constexpr double kCellSigmas = 3.0;
//! a neighbour's line this close to the corner (px, beyond the margin) leaves no cell: not used
constexpr double kMinCellHalfWidth = 2.0;
//! the smallest sine of the angle between a corner's edges (the fit's kMaxEdgeCos = 0.9)
constexpr double kMinEdgeSine = 0.43;

} // namespace

double neighbourRadius(int halfW, int halfH)
{
    // a neighbour at distance d along one edge has its line d sin(theta) from the corner; it
    // reaches the window when that is below the half-diagonal R plus the margin (at most R)
    return (2 * std::hypot(halfW, halfH) + kInputSlack + 1) / kMinEdgeSine;
}

CornerIndex::CornerIndex(const std::vector<Point2d>& pts, double radius) : pts_(pts), radius_(radius)
{
    double x1 = -std::numeric_limits<double>::max(), y1 = x1;
    x0_ = y0_ = std::numeric_limits<double>::max();
    for (const Point2d& p : pts)
    {
        if (!(std::isfinite(p.x) && std::isfinite(p.y))) continue;
        x0_ = std::min(x0_, p.x); y0_ = std::min(y0_, p.y); x1 = std::max(x1, p.x); y1 = std::max(y1, p.y);
    }
    if (!(x1 >= x0_)) return;  // no finite point
    // buckets of at least the radius, and not many more than points
    cell_ = std::max(radius, 1.0);
    const double area = std::max((x1 - x0_) * (y1 - y0_), 1.0);
    cell_ = std::max(cell_, std::sqrt(area / (4.0 * pts.size() + 16)));
    gx_ = (int)std::min((x1 - x0_) / cell_, 1e4) + 1;
    gy_ = (int)std::min((y1 - y0_) / cell_, 1e4) + 1;
    start_.assign((size_t)gx_ * gy_ + 1, 0);
    auto bucket = [&](const Point2d& p) { return (int)((p.y - y0_) / cell_) * gx_ + (int)((p.x - x0_) / cell_); };
    for (const Point2d& p : pts)
        if (std::isfinite(p.x) && std::isfinite(p.y)) start_[bucket(p) + 1]++;
    for (size_t b = 1; b < start_.size(); b++) start_[b] += start_[b - 1];
    order_.resize(start_.back());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (int k = 0; k < (int)pts.size(); k++)
        if (std::isfinite(pts[k].x) && std::isfinite(pts[k].y)) order_[fill[bucket(pts[k])]++] = k;
}

void CornerIndex::near(int self, std::vector<int>& out) const
{
    out.clear();
    const Point2d p = pts_[self];
    if (gx_ == 0 || !(std::isfinite(p.x) && std::isfinite(p.y))) return;
    const int bx = (int)((p.x - x0_) / cell_), by = (int)((p.y - y0_) / cell_);
    for (int y = std::max(by - 1, 0); y <= std::min(by + 1, gy_ - 1); y++)
        for (int x = std::max(bx - 1, 0); x <= std::min(bx + 1, gx_ - 1); x++)
            for (int m = start_[y * gx_ + x]; m < start_[y * gx_ + x + 1]; m++)
            {
                const Point2d d = pts_[order_[m]] - p;
                if (order_[m] != self && d.x * d.x + d.y * d.y <= radius_ * radius_) out.push_back(order_[m]);
            }
}

bool cornerCell(const CornerFit& fit, Point center, Size win, Point2d c, const std::vector<Neighbour>& nb, CornerCell& cell)
{
    cell = CornerCell();
    const double R = std::hypot(win.width, win.height);
    // the fitted edges and blur, or where the fit failed (the neighbours' edges may have drawn it
    // away) the initial ones, which those edges, parallel to the corner's, do not turn
    const bool fitted = fit.status < CORNER_FAILED && fit.sigma > 0;
    const double angle[2] = {fitted ? fit.alpha : fit.initAlpha, fitted ? fit.beta : fit.initBeta};
    const double blur = fitted ? fit.sigma : fit.initSigma;
    if (nb.empty() || !(blur > 0) || !(std::abs(std::sin(angle[1] - angle[0])) >= kMinEdgeSine))
        return false;
    const double sigma = std::min(blur, R / kCellSigmas);  // (the margin at most R: neighbourRadius)
    for (int k = 0; k < 2; k++)
    {
        // the nearest neighbour on either side of the corner along edge k
        const double ex = std::cos(angle[k]), ey = std::sin(angle[k]);
        double best[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
        Point2d near[2];
        double slack[2] = {0, 0};
        for (const Neighbour& q : nb)
        {
            const Point2d r(q.p.x - center.x - c.x, q.p.y - center.y - c.y);
            const double along = r.x * ex + r.y * ey, across = r.x * ey - r.y * ex;
            if (std::abs(along) < kMinNeighbourDistance || std::abs(across) > kCellAlignment * std::abs(along)) continue;
            const int side = along > 0;
            if (std::abs(along) < best[side]) { best[side] = std::abs(along); near[side] = r; slack[side] = q.slack; }
        }
        // a side without one mirrors the other (a board's outer squares end a spacing beyond its
        // last corners; a marker's corner loses only pixels it does not need)
        for (int side = 0; side < 2; side++)
            if (!std::isfinite(best[side]) && std::isfinite(best[1 - side]))
            {
                best[side] = best[1 - side];
                near[side] = -near[1 - side];
                slack[side] = slack[1 - side];
            }
        // the line through each along the other edge: keep n . x <= n . q - margin, n its normal
        // towards the neighbour
        const double o = angle[1 - k];
        for (int side = 0; side < 2; side++)
        {
            if (!std::isfinite(best[side])) continue;
            const Point2d r = near[side];
            double nx = std::sin(o), ny = -std::cos(o);
            if (nx * r.x + ny * r.y < 0) { nx = -nx; ny = -ny; }
            const double margin = kCellSigmas * sigma + slack[side] + 0.5 * (std::abs(nx) + std::abs(ny));
            const double gap = nx * r.x + ny * r.y - margin;  // from the corner to the cell's border
            if (gap < kMinCellHalfWidth) continue;
            const double limit = nx * c.x + ny * c.y + gap;
            // (the window's farthest pixel along n)
            if (std::abs(nx) * win.width + std::abs(ny) * win.height <= limit) continue;
            cell.nx[cell.n] = nx; cell.ny[cell.n] = ny; cell.c[cell.n] = limit;
            cell.n++;
        }
    }
    return cell.n > 0;
}

}} // namespace cv::subpix
