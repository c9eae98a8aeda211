// The annotation-time model the oracle tests charge with: distinct values, so each term of a charge
// is visible in the total.
#pragma once

#include "surround/learn/oracle.hpp"

namespace surround::test_support {

inline learn::AnnotationTimeModel distinct_times() {
  learn::AnnotationTimeModel m;
  m.click = 2.0;
  m.draw_box = 7.0;
  m.frame_look = 1.0;
  m.crop_decision = 3.0;
  m.mark_crop = 0.5;
  return m;
}

}  // namespace surround::test_support
