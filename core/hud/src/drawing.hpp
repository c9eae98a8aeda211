// Private: line styles shared by the camera view and the panel.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "surround/common/types.hpp"

namespace surround::hud::detail {

// Draws a polyline in the style of a lane marking: solid, dashed (dash_px on, dash_px off along
// the arc length), or dots (one every dot_spacing_px); kNotDetected draws nothing.
void draw_marking(cv::Mat& image, const std::vector<cv::Point2d>& points, MarkingType marking, const cv::Scalar& color,
                  int thickness, double dash_px, double dot_spacing_px);

std::vector<cv::Point> to_int_points(const std::vector<cv::Point2d>& points);

// Text with a dark backing box so it stays readable on any image; returns the box.
cv::Rect draw_label(cv::Mat& image, const std::string& text, cv::Point bottom_left, double scale,
                    const cv::Scalar& color);

}  // namespace surround::hud::detail
