// The one place where surround.v1 protos meet core types.
#pragma once

#include <optional>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"
#include "surround/pipeline/pipeline.hpp"
#include "surround/v1/perception_service.pb.h"
#include "surround/v1/result.pb.h"
#include "surround/v1/sensor.pb.h"

namespace surround::server {

// Proto -> core. Checks what the proto allows but core cannot represent (a raw image whose
// stride or size do not match its data, an unknown enum value); value ranges are checked by
// pipeline::validate_frame.
Result<pipeline::FrameInput> frame_from_proto(const v1::SensorFrame& frame, std::uint64_t frame_index);
Result<camera::PinholeCamera> camera_from_proto(const v1::CameraCalibration& calibration);

v1::CameraCalibration camera_to_proto(const camera::PinholeCamera& camera, const std::string& camera_id);
void result_to_proto(const PerceptionResult& result, v1::PerceptionResult* out);
// Core types from a result proto (clients use it, e.g. the HUD and the evaluation tools).
PerceptionResult result_from_proto(const v1::PerceptionResult& result);

void can_to_proto(const CanSample& c, v1::CanSample* out);
void scan_to_proto(const ObjectScan& s, v1::ObjectScan* out);

}  // namespace surround::server
