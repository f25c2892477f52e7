"""Checks subpix_calibrate --mrcal-corners' files against mrcal's corners cache format (a vnlog
"# filename x y weight", each image's board points in board order, "-" for a point to leave out).
  python3 check_mrcal_cache.py MODEL_VNL CORNERSUBPIX_VNL POINTS_PER_VIEW REMOVED_BY_SELF_CHECK WIDTH HEIGHT"""
import statistics
import sys


def read(path, per_view, width, height):
    with open(path) as f:
        lines = f.read().splitlines()
    assert lines[0] == "# filename x y weight", f"{path}: header {lines[0]!r}"
    views = {}
    for line in lines[1:]:
        name, x, y, w = line.split()
        assert not views or name in views or len(views[list(views)[-1]]) == per_view, f"{path}: a view cut short before {name}"
        views.setdefault(name, []).append((float(x), float(y), None if w == "-" else float(w)))
    for name, pts in views.items():
        assert len(pts) == per_view, f"{path}: {name} has {len(pts)} points, not {per_view}"
        for x, y, w in pts:
            assert 0 <= x < width and 0 <= y < height, f"{path}: {name} ({x}, {y}) outside the image"
            assert w is None or 0 < w < 100, f"{path}: {name} weight {w}"
    return views


def main():
    model_path, csp_path = sys.argv[1], sys.argv[2]
    per_view, removed, width, height = (int(a) for a in sys.argv[3:7])
    model = read(model_path, per_view, width, height)
    csp = read(csp_path, per_view, width, height)
    assert list(model) == list(csp) and len(model) >= 3, "the two files name other views"
    rejects = sum(w is None for pts in model.values() for _, _, w in pts)
    assert rejects == removed, f"{rejects} points left out, the self-check removed {removed}"
    weights = [w for pts in model.values() for _, _, w in pts if w is not None]
    # the nominal sigma is the upper median of the corners' sigmas: the weight 1 is the lower median
    med = statistics.median_low(weights)
    assert abs(med - 1) < 1e-3, f"the median weight is {med}, not 1"
    assert max(weights) / min(weights) > 1.5, "the weights do not vary"
    assert all(w == 1 for pts in csp.values() for _, _, w in pts), "cv::cornerSubPix's corners weigh 1, none left out"
    moved = [abs(a[0] - b[0]) + abs(a[1] - b[1]) for n in model for a, b in zip(model[n], csp[n])]
    assert 0 < statistics.median(moved) < 1, f"the two refinements' corners differ by a median of {statistics.median(moved)} px"
    print(f"{len(model)} views, {len(weights)} weighted points (weights {min(weights):.3f}..{max(weights):.3f}), {rejects} left out")


if __name__ == "__main__":
    main()
