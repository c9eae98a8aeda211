// Private: each record type of the drive format <-> its JSON object (docs/drive_format.md).
// The parse_* functions throw detail::RecordError naming the key.
#pragma once

#include <nlohmann/json.hpp>

#include "json_fields.hpp"
#include "surround/drive/drive.hpp"

namespace surround::drive::detail {

const char* turn_signal_name(TurnSignal s);
const char* sensor_kind_name(SensorKind k);
const char* boundary_position_name(BoundaryPosition p);

nlohmann::json to_json(const DriveInfo& info);
nlohmann::json to_json(const CanSample& sample);
nlohmann::json to_json(const ObjectScan& scan);
nlohmann::json to_json(const GroundTruthFrame& frame);

DriveInfo parse_drive_info(const nlohmann::json& j);
CanSample parse_can(const nlohmann::json& j);
ObjectScan parse_scan(const nlohmann::json& j);
GroundTruthFrame parse_ground_truth(const nlohmann::json& j);

TurnSignal parse_turn_signal(const std::string& key, const std::string& value);

}  // namespace surround::drive::detail
