// Line plots drawn with OpenCV (axes, ticks, labels, legend) for surround-al.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace surround::al {

struct Series {
  std::string name;
  cv::Scalar colour;                 // BGR
  std::vector<cv::Point2d> points;   // (x, y) in data units, drawn in the order given
};

struct PlotSpec {
  std::string title, x_label, y_label;
  double x_max = 1.0, y_max = 1.0;   // axes run from 0 to these
};

// A 940x640 white image with the curves, axes with 5 ticks each, labels and a legend.
cv::Mat draw_plot(const PlotSpec& spec, const std::vector<Series>& series);

}  // namespace surround::al
