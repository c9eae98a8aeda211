#include "surround/common/types.hpp"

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

}  // namespace surround
