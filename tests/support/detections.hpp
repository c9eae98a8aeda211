// Hand-placed image detections for the tests of the detectors, trackers and active learning.
#pragma once

#include "surround/common/perception_result.hpp"

namespace surround::test_support {

// A detection box [px] (left, top, width, height) with its score in [0, 1].
inline ImageDetection detection_box(double left_px, double top_px, double width_px, double height_px, double score) {
  ImageDetection d;
  d.left_px = left_px;
  d.top_px = top_px;
  d.width_px = width_px;
  d.height_px = height_px;
  d.score = score;
  return d;
}

}  // namespace surround::test_support
