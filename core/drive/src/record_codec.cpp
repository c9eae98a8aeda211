#include "record_codec.hpp"

#include <array>
#include <cmath>

namespace surround::drive::detail {
namespace {

constexpr double kCovarianceTolerance = 1e-9;  // [m^4] slack on det >= 0 for rounding

template <typename Enum, std::size_t N>
Enum parse_enum(const std::string& key, const std::string& value, const std::array<Enum, N>& values,
                const char* (*name)(Enum)) {
  std::string allowed;
  for (Enum e : values) {
    if (value == name(e)) return e;
    allowed += (allowed.empty() ? "" : "|") + std::string(name(e));
  }
  fail(key, "= '" + value + "' is not one of " + allowed);
}

constexpr std::array<TurnSignal, 4> kTurnSignals = {TurnSignal::kOff, TurnSignal::kLeft, TurnSignal::kRight,
                                                    TurnSignal::kHazard};
constexpr std::array<SensorKind, 2> kSensorKinds = {SensorKind::kRadar, SensorKind::kLidar};
constexpr std::array<ObjectClass, 6> kObjectClasses = {ObjectClass::kUnknown,    ObjectClass::kCar,
                                                       ObjectClass::kTruck,      ObjectClass::kMotorcycle,
                                                       ObjectClass::kPedestrian, ObjectClass::kBicycle};
constexpr std::array<MarkingType, 4> kMarkings = {MarkingType::kNotDetected, MarkingType::kSolid, MarkingType::kDashed,
                                                  MarkingType::kBottsDots};
constexpr std::array<BoundaryPosition, 4> kBoundaryPositions = {BoundaryPosition::kLeftOfLeftLane,
                                                                BoundaryPosition::kEgoLeft, BoundaryPosition::kEgoRight,
                                                                BoundaryPosition::kRightOfRightLane};

ObjectClass parse_class(const JsonFields& f, const std::string& key) {
  return parse_enum(f.key_path(key), f.string_or(key, "unknown"), kObjectClasses, object_class_name);
}

int to_int(const JsonFields& f, const std::string& key, std::int64_t v) {
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    fail(f.key_path(key), "= " + std::to_string(v) + " does not fit a 32-bit integer");
  }
  return static_cast<int>(v);
}

ImageBoxTruth parse_image_box(const JsonFields& f) {
  ImageBoxTruth b;
  b.left_px = f.number("left_px");
  b.top_px = f.number("top_px");
  b.width_px = f.number("width_px");
  b.height_px = f.number("height_px");
  b.visible_fraction = f.number("visible_fraction");
  if (b.width_px <= 0) fail(f.key_path("width_px"), "= " + format_double(b.width_px) + " must be positive");
  if (b.height_px <= 0) fail(f.key_path("height_px"), "= " + format_double(b.height_px) + " must be positive");
  if (b.visible_fraction < 0 || b.visible_fraction > 1) {
    fail(f.key_path("visible_fraction"), "= " + format_double(b.visible_fraction) + " is out of range: allowed [0, 1]");
  }
  return b;
}

}  // namespace

const char* turn_signal_name(TurnSignal s) {
  switch (s) {
    case TurnSignal::kOff:
      return "off";
    case TurnSignal::kLeft:
      return "left";
    case TurnSignal::kRight:
      return "right";
    case TurnSignal::kHazard:
      return "hazard";
  }
  return "off";
}

const char* sensor_kind_name(SensorKind k) { return k == SensorKind::kRadar ? "radar" : "lidar"; }

const char* boundary_position_name(BoundaryPosition p) {
  switch (p) {
    case BoundaryPosition::kLeftOfLeftLane:
      return "left_of_left_lane";
    case BoundaryPosition::kEgoLeft:
      return "ego_left";
    case BoundaryPosition::kEgoRight:
      return "ego_right";
    case BoundaryPosition::kRightOfRightLane:
      return "right_of_right_lane";
  }
  return "ego_left";
}

TurnSignal parse_turn_signal(const std::string& key, const std::string& value) {
  return parse_enum(key, value, kTurnSignals, turn_signal_name);
}

nlohmann::json to_json(const DriveInfo& info) {
  return {{"format_version", info.format_version},
          {"name", info.name},
          {"source", info.source},
          {"preset", info.preset},
          {"seed", info.seed},
          {"duration", info.duration},
          {"lane_count", info.lane_count}};
}

nlohmann::json to_json(const CanSample& s) {
  return {{"t_ns", s.timestamp_ns},
          {"speed", s.speed},
          {"yaw_rate", s.yaw_rate},
          {"steering_angle", s.steering_angle},
          {"accel", s.longitudinal_acceleration},
          {"turn_signal", turn_signal_name(s.turn_signal)}};
}

nlohmann::json to_json(const ObjectScan& scan) {
  nlohmann::json objects = nlohmann::json::array();
  for (const ObjectMeasurement& m : scan.objects) {
    nlohmann::json o = {{"id", m.object_id}, {"x", m.position.x()}, {"z", m.position.y()}};
    if (m.relative_velocity) {
      o["vx"] = m.relative_velocity->x();
      o["vz"] = m.relative_velocity->y();
    }
    if (m.width) o["width"] = *m.width;
    if (m.length) o["length"] = *m.length;
    if (m.heading) o["heading"] = *m.heading;
    if (m.position_covariance) {
      const Eigen::Matrix2d& c = *m.position_covariance;
      o["cov"] = {c(0, 0), c(0, 1), c(1, 1)};
    }
    o["class"] = object_class_name(m.object_class);
    objects.push_back(std::move(o));
  }
  return {{"t_ns", scan.timestamp_ns},
          {"sensor", sensor_kind_name(scan.kind)},
          {"sensor_id", scan.sensor_id},
          {"objects", std::move(objects)}};
}

nlohmann::json to_json(const GroundTruthFrame& frame) {
  const EgoTruth& e = frame.ego;
  nlohmann::json ego = {{"world_x", e.world_position.x()},
                        {"world_y", e.world_position.y()},
                        {"world_heading", e.world_heading},
                        {"speed", e.speed},
                        {"accel", e.acceleration},
                        {"yaw_rate", e.yaw_rate},
                        {"station", e.station},
                        {"lane", e.lane},
                        {"lateral_in_lane", e.lateral_in_lane}};
  nlohmann::json vehicles = nlohmann::json::array();
  for (const VehicleTruth& v : frame.vehicles) {
    nlohmann::json vehicle = {{"id", v.id},
                              {"x", v.position.x()},
                              {"z", v.position.y()},
                              {"vx", v.velocity.x()},
                              {"vz", v.velocity.y()},
                              {"width", v.width},
                              {"length", v.length},
                              {"heading", v.heading},
                              {"accel", v.acceleration},
                              {"lane_index", v.lane_index},
                              {"class", object_class_name(v.object_class)}};
    if (v.image_box) {
      const ImageBoxTruth& b = *v.image_box;
      vehicle["image_box"] = {{"left_px", b.left_px},
                              {"top_px", b.top_px},
                              {"width_px", b.width_px},
                              {"height_px", b.height_px},
                              {"visible_fraction", b.visible_fraction}};
    }
    vehicles.push_back(std::move(vehicle));
  }
  nlohmann::json boundaries = nlohmann::json::array();
  for (const LaneBoundary& b : frame.boundaries) {
    boundaries.push_back({{"position", boundary_position_name(b.position)},
                          {"lateral_offset", b.lateral_offset},
                          {"heading", b.heading},
                          {"curvature", b.curvature},
                          {"curvature_rate", b.curvature_rate},
                          {"marking", marking_type_name(b.marking)},
                          {"confidence", b.confidence}});
  }
  return {{"t_ns", frame.timestamp_ns},
          {"ego", std::move(ego)},
          {"vehicles", std::move(vehicles)},
          {"boundaries", std::move(boundaries)}};
}

DriveInfo parse_drive_info(const nlohmann::json& j) {
  JsonFields f(j, "");
  DriveInfo info;
  const std::int64_t version = f.integer("format_version");
  if (version < 1 || version > kDriveFormatVersion) {
    fail("format_version", "= " + std::to_string(version) + " is not supported: this reader reads version 1 to " +
                               std::to_string(kDriveFormatVersion) + " (a newer Surround wrote it?)");
  }
  info.format_version = static_cast<int>(version);
  info.name = f.string("name");
  info.source = f.string("source");
  if (info.source != "synthetic" && info.source != "recorded") {
    fail("source", "= '" + info.source + "' is not one of synthetic|recorded");
  }
  info.preset = f.string_or("preset", "");
  info.seed = f.unsigned_integer_or("seed", 0);
  info.duration = f.number("duration");
  if (info.duration < 0) fail("duration", "= " + format_double(info.duration) + " must not be negative");
  const std::int64_t lanes = f.integer_or("lane_count", 0);
  if (lanes < 0 || lanes > 100) fail("lane_count", "= " + std::to_string(lanes) + " is out of range: allowed [0, 100]");
  info.lane_count = static_cast<int>(lanes);
  return info;
}

CanSample parse_can(const nlohmann::json& j) {
  JsonFields f(j, "");
  CanSample s;
  s.timestamp_ns = f.integer("t_ns");
  s.speed = f.number("speed");
  s.yaw_rate = f.number("yaw_rate");
  s.steering_angle = f.number("steering_angle");
  s.longitudinal_acceleration = f.number("accel");
  s.turn_signal = parse_turn_signal("turn_signal", f.string("turn_signal"));
  return s;
}

ObjectScan parse_scan(const nlohmann::json& j) {
  JsonFields f(j, "");
  ObjectScan scan;
  scan.timestamp_ns = f.integer("t_ns");
  scan.kind = parse_enum(std::string("sensor"), f.string("sensor"), kSensorKinds, sensor_kind_name);
  scan.sensor_id = f.string("sensor_id");
  const nlohmann::json& objects = f.array("objects");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    JsonFields o(objects[i], "objects[" + std::to_string(i) + "].");
    ObjectMeasurement m;
    m.object_id = to_int(o, "id", o.integer("id"));
    m.position = {o.number("x"), o.number("z")};
    const bool has_vx = o.has("vx"), has_vz = o.has("vz");
    if (has_vx != has_vz) fail(o.key_path(has_vx ? "vz" : "vx"), "is missing: 'vx' and 'vz' come as a pair");
    if (has_vx) m.relative_velocity = Eigen::Vector2d(o.number("vx"), o.number("vz"));
    m.width = o.optional_number("width");
    m.length = o.optional_number("length");
    m.heading = o.optional_number("heading");
    if (m.width && *m.width < 0) fail(o.key_path("width"), "= " + format_double(*m.width) + " must not be negative");
    if (m.length && *m.length < 0)
      fail(o.key_path("length"), "= " + format_double(*m.length) + " must not be negative");
    if (o.has("cov")) {
      const nlohmann::json& cov = o.array("cov");
      if (cov.size() != 3)
        fail(o.key_path("cov"), "must hold 3 numbers [xx, xz, zz], got " + std::to_string(cov.size()));
      const nlohmann::json named = {{"xx", cov[0]}, {"xz", cov[1]}, {"zz", cov[2]}};
      JsonFields c(named, o.key_path("cov."));
      const double xx = c.number("xx"), xz = c.number("xz"), zz = c.number("zz");
      if (xx < 0 || zz < 0 || xz * xz > xx * zz + kCovarianceTolerance) {
        fail(o.key_path("cov"), "= [" + format_double(xx) + ", " + format_double(xz) + ", " + format_double(zz) +
                                    "] is not a covariance (needs xx >= 0, zz >= 0, xz^2 <= xx zz)");
      }
      Eigen::Matrix2d m2;
      m2 << xx, xz, xz, zz;
      m.position_covariance = m2;
    }
    m.object_class = parse_class(o, "class");
    scan.objects.push_back(std::move(m));
  }
  return scan;
}

GroundTruthFrame parse_ground_truth(const nlohmann::json& j) {
  JsonFields f(j, "");
  GroundTruthFrame frame;
  frame.timestamp_ns = f.integer("t_ns");
  JsonFields e(f.object("ego"), "ego.");
  EgoTruth& ego = frame.ego;
  ego.world_position = {e.number("world_x"), e.number("world_y")};
  ego.world_heading = e.number("world_heading");
  ego.speed = e.number("speed");
  ego.acceleration = e.number("accel");
  ego.yaw_rate = e.number("yaw_rate");
  ego.station = e.number("station");
  ego.lane = to_int(e, "lane", e.integer("lane"));
  ego.lateral_in_lane = e.number("lateral_in_lane");
  const nlohmann::json& vehicles = f.array("vehicles");
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    JsonFields v(vehicles[i], "vehicles[" + std::to_string(i) + "].");
    VehicleTruth t;
    t.id = to_int(v, "id", v.integer("id"));
    t.position = {v.number("x"), v.number("z")};
    t.velocity = {v.number("vx"), v.number("vz")};
    t.width = v.number("width");
    t.length = v.number("length");
    t.heading = v.number("heading");
    t.acceleration = v.number("accel");
    t.lane_index = to_int(v, "lane_index", v.integer("lane_index"));
    t.object_class = parse_class(v, "class");
    if (v.has("image_box")) t.image_box = parse_image_box(JsonFields(v.object("image_box"), v.key_path("image_box.")));
    frame.vehicles.push_back(std::move(t));
  }
  const nlohmann::json& boundaries = f.array("boundaries");
  for (std::size_t i = 0; i < boundaries.size(); ++i) {
    JsonFields b(boundaries[i], "boundaries[" + std::to_string(i) + "].");
    LaneBoundary lb;
    lb.position = parse_enum(b.key_path("position"), b.string("position"), kBoundaryPositions, boundary_position_name);
    lb.lateral_offset = b.number("lateral_offset");
    lb.heading = b.number("heading");
    lb.curvature = b.number("curvature");
    lb.curvature_rate = b.number("curvature_rate");
    lb.marking = parse_enum(b.key_path("marking"), b.string("marking"), kMarkings, marking_type_name);
    lb.confidence = b.number("confidence");
    frame.boundaries.push_back(std::move(lb));
  }
  return frame;
}

}  // namespace surround::drive::detail
