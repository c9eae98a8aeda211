#include "drawing.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

namespace surround::hud::detail {

std::vector<cv::Point> to_int_points(const std::vector<cv::Point2d>& points) {
  std::vector<cv::Point> out;
  out.reserve(points.size());
  for (const auto& p : points) out.emplace_back(cvRound(p.x), cvRound(p.y));
  return out;
}

void draw_marking(cv::Mat& image, const std::vector<cv::Point2d>& points, MarkingType marking, const cv::Scalar& color,
                  int thickness, double dash_px, double dot_spacing_px) {
  if (points.size() < 2 || marking == MarkingType::kNotDetected) return;
  if (marking == MarkingType::kSolid) {
    cv::polylines(image, to_int_points(points), false, color, thickness, cv::LINE_AA);
    return;
  }
  // Walk the polyline by arc length; dashes toggle every dash_px, dots fall every dot_spacing_px.
  const double period = marking == MarkingType::kDashed ? dash_px : dot_spacing_px;
  double travelled = 0.0;      // [px] along the polyline
  double next_event = period;  // [px] next toggle or dot
  bool pen_down = true;
  if (marking == MarkingType::kBottsDots) {
    cv::circle(image, points.front(), thickness + 1, color, cv::FILLED, cv::LINE_AA);
  }
  for (std::size_t i = 1; i < points.size(); ++i) {
    cv::Point2d a = points[i - 1];
    const cv::Point2d b = points[i];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    double done = 0.0;
    while (travelled + (length - done) >= next_event) {
      const double step = next_event - travelled;
      const cv::Point2d p = a + (b - a) * (step / std::max(length - done, 1e-9));
      if (marking == MarkingType::kDashed) {
        if (pen_down) cv::line(image, a, p, color, thickness, cv::LINE_AA);
        pen_down = !pen_down;
      } else {
        cv::circle(image, p, thickness + 1, color, cv::FILLED, cv::LINE_AA);
      }
      done += step;
      travelled = next_event;
      next_event += period;
      a = p;
    }
    if (marking == MarkingType::kDashed && pen_down) cv::line(image, a, b, color, thickness, cv::LINE_AA);
    travelled += length - done;
  }
}

cv::Rect draw_label(cv::Mat& image, const std::string& text, cv::Point bottom_left, double scale,
                    const cv::Scalar& color) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  const cv::Rect box(bottom_left.x - 2, bottom_left.y - size.height - 2, size.width + 4, size.height + baseline + 4);
  cv::rectangle(image, box, cv::Scalar(20, 20, 20), cv::FILLED);
  cv::putText(image, text, bottom_left, cv::FONT_HERSHEY_SIMPLEX, scale, color, 1, cv::LINE_AA);
  return box;
}

}  // namespace surround::hud::detail
