// Studies of subpix_bench that live in their own files.
#ifndef SUBPIX_BENCH_MARKERS_HPP
#define SUBPIX_BENCH_MARKERS_HPP
#include <string>

//! ArUco marker corners and ChArUco inner corners on exact renders (bench_markers.cpp)
std::string markerStudy(int trials);

#endif
