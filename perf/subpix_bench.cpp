// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Benchmark study of cornerSubPixModel: accuracy against the Cramér–Rao lower bound on the
// synthetic protocol of Yang et al. 2018, Sec. 4.1, the radial-distortion sweep (their Fig. 9),
// and speed as a ratio to cv::cornerSubPix measured in the same run on the same corners; one file
// per study (bench_*.cpp), the shared parts in bench_common.hpp.
//
//   subpix_bench accuracy   [--trials N] [--out FILE.md]
//   subpix_bench distortion [--trials N] [--out FILE.md]   (with the lens given: the straightened fit)
//   subpix_bench fisheye    [--trials N] [--out FILE.md]   (cv::fisheye lens, field angles 0..80 degrees)
//   subpix_bench speed      [--trials N] [--out FILE.md]
//   subpix_bench windows    [--out FILE.md]   (the speed study's window-size table alone)
//   subpix_bench pnp        [--trials N] [--out FILE.md]
//   subpix_bench pose       [--trials N] [--out FILE.md]
//   subpix_bench posecov    [--trials N] [--out FILE.md]   (coverage of solvePnPWeightedEx's covariance)
//   subpix_bench lcorner    [--trials N] [--out FILE.md]   (L-corners vs the L-model's CRLB)
//   subpix_bench features   [--data DIR] [--out FILE.md]   (goodFeaturesToTrack corners on photos)
//   subpix_bench markers    [--trials N] [--out FILE.md]   (ArUco and ChArUco corners, bench_markers.cpp)
//   subpix_bench robustness [--trials N] [--out FILE.md]   (uneven light, clipping, JPEG, defocus, motion blur)
//   subpix_bench coverage   [--trials N] [--out FILE.md]   (the corner covariance under camera noise)
//   subpix_bench neighbours [--trials N] [--out FILE.md]   (boards with small squares: error vs winSize)
//   subpix_bench plot       [--outdir DIR]   (figures from DIR/accuracy.md and DIR/distortion.md)
//   subpix_bench all        [--trials N] [--outdir DIR]
#include "bench_common.hpp"
#include "bench_markers.hpp"
#include <fstream>

using namespace bench;

namespace {

void emit(const std::string& text, const std::string& path)
{
    std::cout << text << std::endl;
    if (!path.empty())
    {
        std::ofstream f(path);
        f << text;
        std::cerr << "wrote " << path << "\n";
    }
}

} // namespace

int main(int argc, char** argv)
{
    std::string what = argc > 1 ? argv[1] : "";
    int trials = -1;
    std::string out, outdir, data;
    for (int i = 2; i < argc; i++)
    {
        const std::string a = argv[i];
        if (a == "--trials" && i + 1 < argc) trials = std::atoi(argv[++i]);
        else if (a == "--out" && i + 1 < argc) out = argv[++i];
        else if (a == "--outdir" && i + 1 < argc) outdir = argv[++i];
        else if (a == "--data" && i + 1 < argc) data = argv[++i];
        else { std::cerr << "unknown argument " << a << "\n"; return 2; }
    }
    try
    {
        if (what == "accuracy") emit(accuracy(trials > 0 ? trials : 100), out);
        else if (what == "distortion") emit(distortion(trials > 0 ? trials : 100), out);
        else if (what == "fisheye") emit(fisheyeSweep(trials > 0 ? trials : 100), out);
        else if (what == "speed") emit(speed(trials > 0 ? trials : 200), out);
        else if (what == "windows") emit(windowSpeed(), out);
        else if (what == "pnp") emit(pnp(trials > 0 ? trials : 500), out);
        else if (what == "pose") emit(pose(trials > 0 ? trials : 50), out);
        else if (what == "posecov") emit(poseCovariance(trials > 0 ? trials : 500), out);
        else if (what == "plot") return plots(outdir.empty() ? std::string("doc/results") : outdir);
        else if (what == "lcorner") emit(lcorners(trials > 0 ? trials : 500), out);
        else if (what == "markers") emit(markerStudy(trials > 0 ? trials : 30), out);
        else if (what == "robustness") emit(robustness(trials > 0 ? trials : 100), out);
        else if (what == "coverage") emit(coverage(trials > 0 ? trials : 200), out);
        else if (what == "neighbours") emit(neighbours(trials > 0 ? trials : 3), out);
        else if (what == "features") emit(features(data.empty() ? std::string("samples/data") : data), out);
        else if (what == "all")
        {
            const std::string d = outdir.empty() ? std::string() : outdir + "/";
            emit(accuracy(trials > 0 ? trials : 100), d.empty() ? "" : d + "accuracy.md");
            emit(distortion(trials > 0 ? trials : 100), d.empty() ? "" : d + "distortion.md");
            emit(fisheyeSweep(trials > 0 ? trials : 100), d.empty() ? "" : d + "fisheye.md");
            emit(speed(trials > 0 ? 2 * trials : 200), d.empty() ? "" : d + "speed.md");
            emit(pnp(trials > 0 ? 5 * trials : 500), d.empty() ? "" : d + "pnp.md");
            emit(pose(trials > 0 ? trials / 2 : 50), d.empty() ? "" : d + "pose.md");
        }
        else
        {
            std::cerr << "usage: subpix_bench accuracy|distortion|fisheye|speed|windows|pnp|pose|posecov|lcorner|features|markers|robustness|coverage|neighbours|plot|all [--trials N] [--out FILE] [--outdir DIR] [--data DIR]\n";
            return 2;
        }
    }
    catch (const cv::Exception& e)
    {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
