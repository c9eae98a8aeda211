#include "surround/common/types.hpp"

#include <cmath>

namespace surround {

const char* object_class_name(ObjectClass c) {
  switch (c) {
    case ObjectClass::kUnknown: return "unknown";
    case ObjectClass::kCar: return "car";
    case ObjectClass::kTruck: return "truck";
    case ObjectClass::kMotorcycle: return "motorcycle";
    case ObjectClass::kPedestrian: return "pedestrian";
    case ObjectClass::kBicycle: return "bicycle";
  }
  return "unknown";
}

const char* marking_type_name(MarkingType m) {
  switch (m) {
    case MarkingType::kNotDetected: return "not_detected";
    case MarkingType::kSolid: return "solid";
    case MarkingType::kDashed: return "dashed";
    case MarkingType::kBottsDots: return "botts_dots";
  }
  return "not_detected";
}

namespace {
double clothoid_x(const LaneBoundary& b, double z) {
  return b.curvature_rate * z * z * z / 6.0 + b.curvature * z * z / 2.0 + std::tan(b.heading) * z + b.lateral_offset;
}
}  // namespace

double lane_boundary_x(const LaneBoundary& b, double z) {
  constexpr double kClothoidRange = 25.0;  // [m] Eq. 7.2: Z0 = +-25 m
  if (std::abs(z) <= kClothoidRange) return clothoid_x(b, z);
  const double z0 = z > 0 ? kClothoidRange : -kClothoidRange;
  // Eq. 7.2: slope of the clothoid at Z0, then a straight line.
  const double m = std::tan(b.heading) + b.curvature * z0 + 0.5 * b.curvature_rate * z0 * z0;
  return m * (z - z0) + clothoid_x(b, z0);
}

}  // namespace surround
