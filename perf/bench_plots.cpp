// This file is part of OpenCV project.
// It is subject to the license terms in the LICENSE file found in the top-level directory
// of this distribution and at http://opencv.org/license.html.

// Figures from the committed tables (doc/results/*.md).
#include "bench_common.hpp"
#include <fstream>

namespace bench {

// ---- figures from the committed tables (doc/results/*.md)
struct Series { std::string name; Scalar color; std::vector<double> y; };

//! a markdown table of numbers: the header's column names and the rows whose first cell is a number
struct Table
{
    std::vector<std::string> cols;
    std::vector<std::vector<double> > rows;
    //! the column named name (the first of that name); -1 when there is none
    int col(const std::string& name) const
    {
        for (size_t i = 0; i < cols.size(); i++)
            if (cols[i] == name) return (int)i;
        return -1;
    }
};

//! the cells of a markdown table row, trimmed
std::vector<std::string> cells(const std::string& line)
{
    std::vector<std::string> out;
    std::stringstream ss(line.substr(1));
    std::string cell;
    while (std::getline(ss, cell, '|'))
    {
        const size_t i = cell.find_first_not_of(' '), j = cell.find_last_not_of(' ');
        out.push_back(i == std::string::npos ? std::string() : cell.substr(i, j - i + 1));
    }
    return out;
}

//! the first table of the file: its header (the row above the |---| line) and its numeric rows
Table readTable(const std::string& path)
{
    std::ifstream f(path);
    Table t;
    std::string line, prev;
    while (std::getline(f, line))
    {
        if (t.cols.empty() && line.compare(0, 4, "|---") == 0 && !prev.empty() && prev[0] == '|') t.cols = cells(prev);
        prev = line;
        if (t.cols.empty() || line.size() < 4 || line[0] != '|' ||
            !(std::isdigit((unsigned char)line[2]) || (line[2] == '-' && std::isdigit((unsigned char)line[3])))) continue;
        std::vector<double> r;
        for (const std::string& c : cells(line)) r.push_back(std::atof(c.c_str()));
        t.rows.push_back(r);
    }
    return t;
}

//! the series of rows (x = column xName, y = each of yNames) where the column selName is sel (any when selName is empty)
bool selectSeries(const Table& t, const std::string& xName, const std::vector<std::string>& yNames, std::vector<double>& x,
                  std::vector<Series>& ser, const std::string& selName = std::string(), double sel = 0)
{
    const int xc = t.col(xName), sc = selName.empty() ? -1 : t.col(selName);
    std::vector<int> yc;
    for (const std::string& n : yNames) yc.push_back(t.col(n));
    if (xc < 0 || (!selName.empty() && sc < 0) || std::find(yc.begin(), yc.end(), -1) != yc.end())
    {
        std::cerr << "error: a column of " << xName << ", " << selName << " or the series is missing\n";
        return false;
    }
    for (const std::vector<double>& r : t.rows)
    {
        if ((int)r.size() < (int)t.cols.size() - 1 || (sc >= 0 && r[sc] != sel)) continue;
        x.push_back(r[xc]);
        for (size_t k = 0; k < yc.size(); k++) ser[k].y.push_back(r[yc[k]]);
    }
    return true;
}

Mat plotPanel(const std::string& title, const std::string& xlabel, const std::vector<double>& x, const std::vector<Series>& ser,
              bool logY, double y0, double y1, double hline = -1)
{
    const int W = 400, H = 320, L = 60, R = 10, T = 30, B = 40;
    Mat img(H, W, CV_8UC3, Scalar(255, 255, 255));
    const double x0 = x.front(), x1 = x.back();
    auto X = [&](double v) { return cvRound(L + (v - x0) / (x1 - x0) * (W - L - R)); };
    auto Y = [&](double v) {
        const double t = logY ? (std::log10(std::max(v, 1e-9)) - std::log10(y0)) / (std::log10(y1) - std::log10(y0)) : (v - y0) / (y1 - y0);
        return cvRound(H - B - t * (H - T - B));
    };
    rectangle(img, Point(L, T), Point(W - R, H - B), Scalar(0, 0, 0));
    const std::vector<double> ticks = logY ? std::vector<double>{0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5}
                                           : std::vector<double>{0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06};
    for (double t : ticks)
    {
        if (t < y0 || t > y1) continue;
        line(img, Point(L, Y(t)), Point(W - R, Y(t)), Scalar(225, 225, 225));
        putText(img, format("%g", t), Point(4, Y(t) + 4), FONT_HERSHEY_SIMPLEX, 0.35, Scalar(0, 0, 0), 1, LINE_AA);
    }
    for (double v : x) putText(img, format("%g", v), Point(X(v) - 8, H - B + 14), FONT_HERSHEY_SIMPLEX, 0.35, Scalar(0, 0, 0), 1, LINE_AA);
    if (hline > 0) line(img, Point(L, Y(hline)), Point(W - R, Y(hline)), Scalar(0, 140, 255), 1, LINE_AA);
    for (size_t k = 0; k < ser.size(); k++)
    {
        for (size_t i = 0; i + 1 < x.size(); i++)
            line(img, Point(X(x[i]), Y(ser[k].y[i])), Point(X(x[i + 1]), Y(ser[k].y[i + 1])), ser[k].color, 2, LINE_AA);
        for (size_t i = 0; i < x.size(); i++) circle(img, Point(X(x[i]), Y(ser[k].y[i])), 3, ser[k].color, FILLED, LINE_AA);
        putText(img, ser[k].name, Point(L + 8, T + 16 + 14 * (int)k), FONT_HERSHEY_SIMPLEX, 0.4, ser[k].color, 1, LINE_AA);
    }
    putText(img, title, Point(L, T - 10), FONT_HERSHEY_SIMPLEX, 0.45, Scalar(0, 0, 0), 1, LINE_AA);
    putText(img, xlabel, Point(W / 2 - 20, H - 8), FONT_HERSHEY_SIMPLEX, 0.4, Scalar(0, 0, 0), 1, LINE_AA);
    return img;
}

//! accuracy.png (RMS error vs sigma_f for each sigma_n, with the CRLB; the paper's Fig. 6) and
//! distortion.png (RMS error vs k1; Fig. 9) from the tables in dir
int plots(const std::string& dir)
{
    const Table acc = readTable(dir + "/accuracy.md"), dis = readTable(dir + "/distortion.md");
    if (acc.rows.empty() || dis.rows.empty()) { std::cerr << "error: no accuracy.md / distortion.md tables in " << dir << "\n"; return 1; }
    const Scalar red(40, 40, 220), blue(200, 90, 0), green(60, 160, 60), black(0, 0, 0), violet(160, 60, 160);
    std::vector<Mat> panels;
    for (double sn : {2.0, 5.0, 10.0, 20.0})
    {
        std::vector<double> x;
        std::vector<Series> ser = {{"cv::cornerSubPix", red, {}}, {"EXACT", blue, {}}, {"TANH", green, {}}, {"CRLB", black, {}}};
        if (!selectSeries(acc, "σ_f", {"cv::cornerSubPix RMS", "cornerSubPixModel EXACT RMS", "cornerSubPixModel TANH RMS", "CRLB"},
                          x, ser, "σ_n", sn)) return 1;
        if (x.size() < 2) continue;
        panels.push_back(plotPanel(format("RMS radial error (px), sigma_n = %g", sn), "sigma_f (px)", x, ser, true, 0.002, 0.5));
    }
    Mat a; hconcat(panels, a);
    imwrite(dir + "/accuracy.png", a);
    std::vector<double> x;
    std::vector<Series> ser = {{"cv::cornerSubPix", red, {}}, {"EXACT", blue, {}}, {"EXACT + curvedEdges", violet, {}},
                               {"CRLB, straight edges", black, {}}, {"CRLB, curved edges (9 parameters)", Scalar(128, 128, 128), {}},
                               {"EXACT + lens", green, {}}};
    if (!selectSeries(dis, "k1", {"cv::cornerSubPix RMS", "cornerSubPixModel EXACT RMS", "EXACT + curvedEdges RMS", "CRLB 7", "CRLB 9",
                                  "cornerSubPixModel + lens RMS"}, x, ser)) return 1;
    imwrite(dir + "/distortion.png", plotPanel("RMS radial error (px), orange: 0.010 target", "k1", x, ser, false, 0, 0.06, 0.010));
    std::cerr << "wrote " << dir << "/accuracy.png, " << dir << "/distortion.png\n";
    return 0;
}

} // namespace bench
