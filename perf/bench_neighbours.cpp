// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Neighbouring corners inside the window: the corner error against the window size on rendered
// boards with small squares, with and without the cells the neighbours bound (CornerModelParams::neighbourCells).
#include "bench_common.hpp"
#include "perf_scenes.hpp"  // boards shared with opencv_perf_subpix

namespace bench {

using subpix_scenes::BoardScene;
using subpix_scenes::boardScene;

namespace {

enum { N_CORNERSUBPIX, N_MODEL, N_WHOLE, N_METHODS };
const char* const kNeighbourMethod[N_METHODS] = {"cv::cornerSubPix", "cornerSubPixModel", "model, whole window"};

//! error of each corner of one board by one method (reported failures: -1)
void boardErrors(const BoardScene& b, int method, int win, std::vector<double>& err)
{
    std::vector<Point2f> c = b.init;
    Mat res;
    if (method == N_CORNERSUBPIX)
        cornerSubPix(b.image, c, Size(win, win), Size(-1, -1), kCrit);
    else
    {
        CornerModelParams prm;
        prm.neighbourCells = method == N_MODEL;
        cornerSubPixModelEx(b.image, c, Size(win, win), Size(-1, -1), kCrit, res, prm);
    }
    for (size_t i = 0; i < c.size(); i++)
    {
        const bool failed = !res.empty() && res.at<double>((int)i, CORNER_COL_STATUS) >= CORNER_FAILED;
        err.push_back(failed ? -1.0 : (double)norm(c[i] - b.truth[i]));
    }
}

} // namespace

std::string neighbours(int boards)
{
    std::ostringstream o;
    o << header("Neighbouring corners inside the window", "build/perf/subpix_bench neighbours --trials " + std::to_string(boards))
      << "Rendered 20×15-corner boards (perf_scenes.hpp boardScene: mild perspective, gray levels 30/220, σ_f = 1, σ_n = 3, "
         "8 bit, initial corners truth + U(−1, 1) px), " << boards << " boards per square size, all 300 corners of a board in one "
         "call; RMS error (px) of the corners that did not fail, failures (error > 0.5 px, or a reported failure) in "
         "parentheses. \"model, whole window\" is cornerSubPixModel with CornerModelParams::neighbourCells = false "
         "(each window fitted whole, as before the cells).\n\n| square px | method |";
    const int wins[] = {3, 5, 7, 9, 11, 13, 15};
    for (int w : wins) o << " winSize " << w << " |";
    o << "\n|---|---|";
    for (size_t k = 0; k < sizeof(wins) / sizeof(wins[0]); k++) o << "---|";
    o << "\n";
    for (double sq : {12.0, 16.0, 24.0})
    {
        std::vector<BoardScene> scenes;
        RNG rng(1200 + (int)sq);
        for (int t = 0; t < boards; t++) scenes.push_back(boardScene(Size(20, 15), sq, 1.0, 3, rng));
        for (int m = 0; m < N_METHODS; m++)
        {
            o << "| " << sq << " | " << kNeighbourMethod[m] << " |";
            for (int w : wins)
            {
                std::vector<double> err;
                for (const BoardScene& b : scenes) boardErrors(b, m, w, err);
                Stats st;
                for (double e : err)
                {
                    if (e < 0 || e > 0.5) st.failures++;
                    else st.err.push_back(e);
                }
                char buf[64];
                snprintf(buf, sizeof(buf), " %.4f (%d) |", st.rms(), st.failures);
                o << buf;
            }
            o << "\n";
        }
    }
    return o.str();
}

} // namespace bench
