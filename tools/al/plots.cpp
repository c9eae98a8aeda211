#include "plots.hpp"

#include <algorithm>
#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace surround::al {

cv::Mat draw_plot(const PlotSpec& spec, const std::vector<Series>& series) {
  const cv::Size size(940, 640);
  const cv::Rect area(90, 60, 560, 500);  // plotting rectangle [px]; the legend sits to its right
  cv::Mat img(size, CV_8UC3, cv::Scalar(255, 255, 255));
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  const cv::Scalar black(0, 0, 0), grid(225, 225, 225);
  const double x_max = spec.x_max > 0 ? spec.x_max : 1.0, y_max = spec.y_max > 0 ? spec.y_max : 1.0;
  auto to_px = [&](cv::Point2d p) {
    const double x = std::clamp(p.x / x_max, 0.0, 1.0), y = std::clamp(p.y / y_max, 0.0, 1.0);
    return cv::Point(area.x + int(x * area.width), area.y + area.height - int(y * area.height));
  };
  char text[64];
  for (int i = 0; i <= 5; ++i) {
    const int x = area.x + area.width * i / 5, y = area.y + area.height - area.height * i / 5;
    cv::line(img, {x, area.y}, {x, area.y + area.height}, grid, 1);
    cv::line(img, {area.x, y}, {area.x + area.width, y}, grid, 1);
    cv::line(img, {x, area.y + area.height}, {x, area.y + area.height + 6}, black, 1);
    cv::line(img, {area.x - 6, y}, {area.x, y}, black, 1);
    std::snprintf(text, sizeof text, "%.2f", x_max * i / 5);
    cv::putText(img, text, {x - 18, area.y + area.height + 24}, font, 0.45, black, 1, cv::LINE_AA);
    std::snprintf(text, sizeof text, "%.2f", y_max * i / 5);
    cv::putText(img, text, {area.x - 52, y + 5}, font, 0.45, black, 1, cv::LINE_AA);
  }
  cv::rectangle(img, area, black, 1);
  cv::putText(img, spec.title, {area.x, 35}, font, 0.65, black, 1, cv::LINE_AA);
  cv::putText(img, spec.x_label, {area.x + area.width / 2 - 60, area.y + area.height + 52}, font, 0.55, black, 1,
              cv::LINE_AA);
  // The y label written vertically: draw it on a strip and rotate.
  cv::Mat strip(28, area.height, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(strip, spec.y_label, {area.height / 2 - 60, 20}, font, 0.55, black, 1, cv::LINE_AA);
  cv::Mat rotated;
  cv::rotate(strip, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  rotated.copyTo(img(cv::Rect(8, area.y, rotated.cols, rotated.rows)));
  for (std::size_t s = 0; s < series.size(); ++s) {
    const auto& ser = series[s];
    for (std::size_t i = 1; i < ser.points.size(); ++i) {
      cv::line(img, to_px(ser.points[i - 1]), to_px(ser.points[i]), ser.colour, 2, cv::LINE_AA);
    }
    for (const auto& p : ser.points) cv::circle(img, to_px(p), 3, ser.colour, cv::FILLED, cv::LINE_AA);
    const int ly = area.y + 20 + int(s) * 26;
    cv::line(img, {area.x + area.width + 20, ly - 5}, {area.x + area.width + 50, ly - 5}, ser.colour, 3, cv::LINE_AA);
    cv::putText(img, ser.name, {area.x + area.width + 58, ly}, font, 0.5, black, 1, cv::LINE_AA);
  }
  return img;
}

}  // namespace surround::al
