// Refines one rendered corner through the installed package; exit code 0 when it lands within 0.02 px.
#include <opencv2/subpix.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

int main()
{
    // board corner (2, 2) at (31.3, 32.6), board rotated by 0.3 rad about the optical axis
    const double f = 40, r = 0.3, x = 2 * std::cos(r) - 2 * std::sin(r), y = 2 * std::sin(r) + 2 * std::cos(r);
    const cv::Mat K = (cv::Mat_<double>(3, 3) << f, 0, 31.3 - f * x, 0, f, 32.6 - f * y, 0, 0, 1);
    const cv::Mat rvec = (cv::Mat_<double>(3, 1) << 0, 0, r), tvec = (cv::Mat_<double>(3, 1) << 0, 0, 1);
    cv::Mat img;
    cv::renderChessboard(img, cv::Rect(0, 0, 64, 64), K, cv::noArray(), rvec, tvec, cv::Size(4, 4), 1.0, 40, 210, 1.0);
    img.convertTo(img, CV_8U);
    std::vector<cv::Point2f> c(1, cv::Point2f(32.0f, 32.0f));
    cv::cornerSubPixModel(img, c, cv::Size(10, 10), cv::Size(-1, -1),
                          cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 50, 1e-4));
    const double err = std::hypot(c[0].x - 31.3, c[0].y - 32.6);
    std::printf("consumer: refined (%.4f, %.4f), error %.5f px\n", c[0].x, c[0].y, err);
    return err < 0.02 ? 0 : 1;
}
