#include "convert.hpp"

#include <cstring>

namespace surround::server {

namespace {

Eigen::Vector2d vec(const v1::Vec2& v) { return {v.x(), v.z()}; }
void set_vec(const Eigen::Vector2d& v, v1::Vec2* out) {
  out->set_x(v.x());
  out->set_z(v.y());
}

ObjectClass class_from_proto(v1::ObjectClass c) {
  switch (c) {
    case v1::OBJECT_CLASS_CAR: return ObjectClass::kCar;
    case v1::OBJECT_CLASS_TRUCK: return ObjectClass::kTruck;
    case v1::OBJECT_CLASS_MOTORCYCLE: return ObjectClass::kMotorcycle;
    case v1::OBJECT_CLASS_PEDESTRIAN: return ObjectClass::kPedestrian;
    case v1::OBJECT_CLASS_BICYCLE: return ObjectClass::kBicycle;
    default: return ObjectClass::kUnknown;
  }
}
v1::ObjectClass class_to_proto(ObjectClass c) { return static_cast<v1::ObjectClass>(static_cast<int>(c)); }

v1::MarkingType marking_to_proto(MarkingType m) { return static_cast<v1::MarkingType>(static_cast<int>(m)); }
MarkingType marking_from_proto(v1::MarkingType m) {
  int v = static_cast<int>(m);
  return (v >= 0 && v <= 3) ? static_cast<MarkingType>(v) : MarkingType::kNotDetected;
}

v1::BoundaryPosition boundary_to_proto(BoundaryPosition p) {
  switch (p) {
    case BoundaryPosition::kLeftOfLeftLane: return v1::BOUNDARY_POSITION_LEFT_OF_LEFT_LANE;
    case BoundaryPosition::kEgoLeft: return v1::BOUNDARY_POSITION_EGO_LEFT;
    case BoundaryPosition::kEgoRight: return v1::BOUNDARY_POSITION_EGO_RIGHT;
    case BoundaryPosition::kRightOfRightLane: return v1::BOUNDARY_POSITION_RIGHT_OF_RIGHT_LANE;
  }
  return v1::BOUNDARY_POSITION_UNSPECIFIED;
}
BoundaryPosition boundary_from_proto(v1::BoundaryPosition p) {
  switch (p) {
    case v1::BOUNDARY_POSITION_LEFT_OF_LEFT_LANE: return BoundaryPosition::kLeftOfLeftLane;
    case v1::BOUNDARY_POSITION_EGO_RIGHT: return BoundaryPosition::kEgoRight;
    case v1::BOUNDARY_POSITION_RIGHT_OF_RIGHT_LANE: return BoundaryPosition::kRightOfRightLane;
    default: return BoundaryPosition::kEgoLeft;
  }
}

}  // namespace

void can_to_proto(const CanSample& c, v1::CanSample* out) {
  out->set_timestamp_ns(c.timestamp_ns);
  out->set_speed(c.speed);
  out->set_yaw_rate(c.yaw_rate);
  out->set_steering_angle(c.steering_angle);
  out->set_longitudinal_acceleration(c.longitudinal_acceleration);
  out->set_turn_signal(static_cast<v1::TurnSignal>(static_cast<int>(c.turn_signal)));
}

void scan_to_proto(const ObjectScan& s, v1::ObjectScan* out) {
  out->set_timestamp_ns(s.timestamp_ns);
  out->set_kind(s.kind == SensorKind::kRadar ? v1::SENSOR_KIND_RADAR : v1::SENSOR_KIND_LIDAR);
  out->set_sensor_id(s.sensor_id);
  for (const ObjectMeasurement& m : s.objects) {
    v1::ObjectMeasurement* o = out->add_objects();
    o->set_object_id(m.object_id);
    set_vec(m.position, o->mutable_position());
    if (m.relative_velocity) set_vec(*m.relative_velocity, o->mutable_relative_velocity());
    if (m.width) o->set_width(*m.width);
    if (m.length) o->set_length(*m.length);
    if (m.heading) o->set_heading(*m.heading);
    if (m.position_covariance) {
      o->mutable_position_covariance()->set_xx((*m.position_covariance)(0, 0));
      o->mutable_position_covariance()->set_xz((*m.position_covariance)(0, 1));
      o->mutable_position_covariance()->set_zz((*m.position_covariance)(1, 1));
    }
    o->set_object_class(class_to_proto(m.object_class));
  }
}

Result<pipeline::FrameInput> frame_from_proto(const v1::SensorFrame& frame, std::uint64_t frame_index) {
  pipeline::FrameInput in;
  in.frame_index = frame_index;
  in.timestamp_ns = frame.timestamp_ns();
  const std::string at = "frame " + std::to_string(frame_index);
  if (frame.has_camera()) {
    const v1::CameraImage& cam = frame.camera();
    pipeline::CameraInput c;
    c.camera_id = cam.camera_id();
    if (cam.has_raw()) {
      const v1::RawImage& raw = cam.raw();
      int channels = 0;
      switch (raw.format()) {
        case v1::PIXEL_FORMAT_GRAY8: channels = 1; break;
        case v1::PIXEL_FORMAT_BGR8:
        case v1::PIXEL_FORMAT_RGB8: channels = 3; break;
        default:
          return invalid_argument(at + ": camera.raw.format must be GRAY8, BGR8 or RGB8");
      }
      if (raw.width() == 0 || raw.height() == 0 || raw.width() > 16384 || raw.height() > 16384) {
        return invalid_argument(at + ": camera.raw is " + std::to_string(raw.width()) + "x" +
                                std::to_string(raw.height()) + " px; each side must be in [1, 16384]");
      }
      const std::uint64_t min_stride = static_cast<std::uint64_t>(raw.width()) * channels;
      if (raw.stride() < min_stride) {
        return invalid_argument(at + ": camera.raw.stride " + std::to_string(raw.stride()) + " is less than width * " +
                                std::to_string(channels) + " = " + std::to_string(min_stride));
      }
      const std::uint64_t need = static_cast<std::uint64_t>(raw.stride()) * raw.height();
      if (raw.data().size() != need) {
        return invalid_argument(at + ": camera.raw.data has " + std::to_string(raw.data().size()) +
                                " bytes; stride * height = " + std::to_string(need));
      }
      cv::Mat view(static_cast<int>(raw.height()), static_cast<int>(raw.width()), channels == 1 ? CV_8UC1 : CV_8UC3,
                   const_cast<char*>(raw.data().data()), raw.stride());
      if (raw.format() == v1::PIXEL_FORMAT_RGB8) {
        cv::Mat bgr(view.size(), CV_8UC3);
        for (int r = 0; r < view.rows; ++r) {
          const auto* src = view.ptr<cv::Vec3b>(r);
          auto* dst = bgr.ptr<cv::Vec3b>(r);
          for (int col = 0; col < view.cols; ++col) dst[col] = {src[col][2], src[col][1], src[col][0]};
        }
        c.raw = bgr;
      } else {
        c.raw = view.clone();
      }
    } else if (cam.has_encoded()) {
      c.encoded.assign(cam.encoded().begin(), cam.encoded().end());
      if (c.encoded.empty()) return invalid_argument(at + ": camera.encoded is empty");
    } else {
      return invalid_argument(at + ": camera has neither encoded nor raw image data");
    }
    in.camera = std::move(c);
  }
  in.can.reserve(frame.can_size());
  for (const v1::CanSample& p : frame.can()) {
    CanSample c;
    c.timestamp_ns = p.timestamp_ns();
    c.speed = p.speed();
    c.yaw_rate = p.yaw_rate();
    c.steering_angle = p.steering_angle();
    c.longitudinal_acceleration = p.longitudinal_acceleration();
    const int ts = static_cast<int>(p.turn_signal());
    c.turn_signal = (ts >= 0 && ts <= 3) ? static_cast<TurnSignal>(ts) : TurnSignal::kOff;
    in.can.push_back(c);
  }
  for (int s = 0; s < frame.scans_size(); ++s) {
    const v1::ObjectScan& p = frame.scans(s);
    ObjectScan scan;
    scan.timestamp_ns = p.timestamp_ns();
    scan.sensor_id = p.sensor_id();
    if (p.kind() == v1::SENSOR_KIND_RADAR) {
      scan.kind = SensorKind::kRadar;
    } else if (p.kind() == v1::SENSOR_KIND_LIDAR) {
      scan.kind = SensorKind::kLidar;
    } else {
      return invalid_argument(at + ": scans[" + std::to_string(s) + "].kind must be SENSOR_KIND_RADAR or SENSOR_KIND_LIDAR");
    }
    for (const v1::ObjectMeasurement& o : p.objects()) {
      ObjectMeasurement m;
      m.object_id = o.object_id();
      m.position = vec(o.position());
      if (o.has_relative_velocity()) m.relative_velocity = vec(o.relative_velocity());
      if (o.has_width()) m.width = o.width();
      if (o.has_length()) m.length = o.length();
      if (o.has_heading()) m.heading = o.heading();
      if (o.has_position_covariance()) {
        Eigen::Matrix2d c;
        c << o.position_covariance().xx(), o.position_covariance().xz(), o.position_covariance().xz(),
            o.position_covariance().zz();
        m.position_covariance = c;
      }
      m.object_class = class_from_proto(o.object_class());
      scan.objects.push_back(m);
    }
    in.scans.push_back(std::move(scan));
  }
  return in;
}

Result<camera::PinholeCamera> camera_from_proto(const v1::CameraCalibration& p) {
  camera::Intrinsics in;
  in.width_px = static_cast<int>(p.width());
  in.height_px = static_cast<int>(p.height());
  in.fx_px = p.fx();
  in.fy_px = p.fy();
  in.cx_px = p.cx();
  in.cy_px = p.cy();
  if (p.distortion_size() > 5) return invalid_argument("camera.distortion has more than 5 coefficients");
  double* d[5] = {&in.k1, &in.k2, &in.p1, &in.p2, &in.k3};
  for (int i = 0; i < p.distortion_size(); ++i) *d[i] = p.distortion(i);
  camera::Extrinsics ex;
  ex.height = p.height_above_ground();
  ex.forward_offset = p.forward_offset();
  ex.lateral_offset = p.lateral_offset();
  ex.pitch = p.pitch();
  ex.yaw = p.yaw();
  ex.roll = p.roll();
  auto cam = camera::PinholeCamera::create(in, ex);
  if (!cam.ok()) return cam.status().with_context("camera calibration");
  return cam;
}

v1::CameraCalibration camera_to_proto(const camera::PinholeCamera& camera, const std::string& camera_id) {
  v1::CameraCalibration p;
  const auto& in = camera.intrinsics();
  const auto& ex = camera.extrinsics();
  p.set_camera_id(camera_id);
  p.set_width(in.width_px);
  p.set_height(in.height_px);
  p.set_fx(in.fx_px);
  p.set_fy(in.fy_px);
  p.set_cx(in.cx_px);
  p.set_cy(in.cy_px);
  for (double k : {in.k1, in.k2, in.p1, in.p2, in.k3}) p.add_distortion(k);
  p.set_height_above_ground(ex.height);
  p.set_forward_offset(ex.forward_offset);
  p.set_lateral_offset(ex.lateral_offset);
  p.set_pitch(ex.pitch);
  p.set_yaw(ex.yaw);
  p.set_roll(ex.roll);
  return p;
}

void result_to_proto(const PerceptionResult& r, v1::PerceptionResult* out) {
  out->set_frame_index(r.frame_index);
  out->set_timestamp_ns(r.timestamp_ns);
  out->set_dropped(r.dropped);
  for (const TrackedObject& t : r.tracks) {
    v1::TrackedObject* o = out->add_tracks();
    o->set_track_id(t.track_id);
    set_vec(t.position, o->mutable_position());
    set_vec(t.velocity, o->mutable_velocity());
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) o->add_covariance(t.covariance(i, j));
    o->set_width(t.width);
    o->set_length(t.length);
    o->set_heading(t.heading);
    o->set_yaw_rate(t.yaw_rate);
    o->set_object_class(class_to_proto(t.object_class));
    o->set_lane_index(t.lane_index);
    o->set_time_since_update(t.time_since_update);
    o->set_age(static_cast<std::uint32_t>(std::max(0, t.age_frames)));
  }
  for (const LaneEstimate& l : r.lanes) {
    v1::LaneBoundary* b = out->add_lanes();
    b->set_position(boundary_to_proto(l.boundary.position));
    b->set_lateral_offset(l.boundary.lateral_offset);
    b->set_heading(l.boundary.heading);
    b->set_curvature(l.boundary.curvature);
    b->set_curvature_rate(l.boundary.curvature_rate);
    b->set_marking(marking_to_proto(l.boundary.marking));
    b->set_confidence(l.boundary.confidence);
    for (const auto& px : l.image_polyline) {
      v1::Pixel* p = b->add_image_polyline();
      p->set_u(px.x());
      p->set_v(px.y());
    }
  }
  for (const ImageDetection& d : r.detections) {
    v1::ImageDetection* o = out->add_detections();
    o->set_left(d.left_px);
    o->set_top(d.top_px);
    o->set_width(d.width_px);
    o->set_height(d.height_px);
    o->set_score(d.score);
    o->set_object_class(class_to_proto(d.object_class));
    o->set_detector(d.detector);
    o->set_track_id(d.track_id);
  }
  for (const ImageVehicle& v : r.vehicles) {
    v1::ImageVehicle* o = out->add_vehicles();
    o->set_track_id(v.track_id);
    o->set_left(v.left_px);
    o->set_top(v.top_px);
    o->set_width(v.width_px);
    o->set_height(v.height_px);
    o->set_score(v.score);
    o->set_missed_frames(static_cast<std::uint32_t>(std::max(0, v.missed_frames)));
    if (v.has_ground_position) set_vec(v.ground_position, o->mutable_ground_position());
    o->set_lane_index(v.lane_index);
    o->set_fused_track_id(v.fused_track_id);
  }
  out->set_horizon_row_px(r.horizon_row_px);
  for (const DrivabilityCell& c : r.cells) {
    v1::DrivabilityCell* o = out->add_cells();
    o->set_row(static_cast<std::uint32_t>(c.row));
    o->set_lane(c.lane);
    for (const auto& corner : c.corners) set_vec(corner, o->add_corners());
    o->set_probability_drivable(c.probability_drivable);
    for (auto id : c.occupant_track_ids) o->add_occupant_track_ids(id);
  }
  for (const Recommendation& rec : r.recommendations) {
    v1::Recommendation* o = out->add_recommendations();
    o->set_side(rec.side == Side::kLeft ? v1::SIDE_LEFT : v1::SIDE_RIGHT);
    o->set_kind(rec.kind == ManeuverKind::kMerge ? v1::MANEUVER_KIND_MERGE : v1::MANEUVER_KIND_LANE_CHANGE);
    o->set_valid(rec.valid);
    o->set_cost(rec.cost);
    o->set_acceleration(rec.acceleration);
    o->set_timing(rec.timing);
    o->set_target_row(rec.target_row);
  }
  for (const StageTiming& t : r.timings) {
    v1::StageTiming* o = out->add_timings();
    o->set_stage(t.stage);
    o->set_duration(t.duration);
  }
  v1::Validity* v = out->mutable_valid();
  v->set_ego_motion(r.ego_motion_valid);
  v->set_tracks(r.tracks_valid);
  v->set_lanes(r.lanes_valid);
  v->set_detections(r.detections_valid);
  v->set_map(r.map_valid);
  v->set_recommendations(r.recommendations_valid);
  v->set_vehicles(r.vehicles_valid);
  out->set_dropped_frames_total(r.dropped_frames_total);
  out->set_ego_speed(r.ego_speed);
  out->set_ego_yaw_rate(r.ego_yaw_rate);
}

PerceptionResult result_from_proto(const v1::PerceptionResult& p) {
  PerceptionResult r;
  r.frame_index = p.frame_index();
  r.timestamp_ns = p.timestamp_ns();
  r.dropped = p.dropped();
  for (const v1::TrackedObject& o : p.tracks()) {
    TrackedObject t;
    t.track_id = o.track_id();
    t.position = vec(o.position());
    t.velocity = vec(o.velocity());
    if (o.covariance_size() == 16) {
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) t.covariance(i, j) = o.covariance(i * 4 + j);
    }
    t.width = o.width();
    t.length = o.length();
    t.heading = o.heading();
    t.yaw_rate = o.yaw_rate();
    t.object_class = class_from_proto(o.object_class());
    t.lane_index = o.lane_index();
    t.time_since_update = o.time_since_update();
    t.age_frames = static_cast<int>(o.age());
    t.confirmed = true;
    r.tracks.push_back(t);
  }
  for (const v1::LaneBoundary& b : p.lanes()) {
    LaneEstimate l;
    l.boundary.position = boundary_from_proto(b.position());
    l.boundary.lateral_offset = b.lateral_offset();
    l.boundary.heading = b.heading();
    l.boundary.curvature = b.curvature();
    l.boundary.curvature_rate = b.curvature_rate();
    l.boundary.marking = marking_from_proto(b.marking());
    l.boundary.confidence = b.confidence();
    for (const v1::Pixel& px : b.image_polyline()) l.image_polyline.emplace_back(px.u(), px.v());
    r.lanes.push_back(l);
  }
  for (const v1::ImageDetection& o : p.detections()) {
    ImageDetection d;
    d.left_px = o.left();
    d.top_px = o.top();
    d.width_px = o.width();
    d.height_px = o.height();
    d.score = o.score();
    d.object_class = class_from_proto(o.object_class());
    d.detector = o.detector();
    d.track_id = o.track_id();
    r.detections.push_back(d);
  }
  for (const v1::ImageVehicle& o : p.vehicles()) {
    ImageVehicle v;
    v.track_id = o.track_id();
    v.left_px = o.left();
    v.top_px = o.top();
    v.width_px = o.width();
    v.height_px = o.height();
    v.score = o.score();
    v.missed_frames = static_cast<int>(o.missed_frames());
    v.has_ground_position = o.has_ground_position();  // presence of the message field
    if (v.has_ground_position) v.ground_position = vec(o.ground_position());
    v.lane_index = o.lane_index();
    v.fused_track_id = o.fused_track_id();
    r.vehicles.push_back(v);
  }
  for (const v1::DrivabilityCell& o : p.cells()) {
    DrivabilityCell c;
    c.row = static_cast<int>(o.row());
    c.lane = o.lane();
    for (int i = 0; i < std::min(4, o.corners_size()); ++i) c.corners[i] = vec(o.corners(i));
    c.probability_drivable = o.probability_drivable();
    c.occupant_track_ids.assign(o.occupant_track_ids().begin(), o.occupant_track_ids().end());
    r.cells.push_back(c);
  }
  for (const v1::Recommendation& o : p.recommendations()) {
    Recommendation rec;
    rec.side = o.side() == v1::SIDE_LEFT ? Side::kLeft : Side::kRight;
    rec.kind = o.kind() == v1::MANEUVER_KIND_MERGE ? ManeuverKind::kMerge : ManeuverKind::kLaneChange;
    rec.valid = o.valid();
    rec.cost = o.cost();
    rec.acceleration = o.acceleration();
    rec.timing = o.timing();
    rec.target_row = o.target_row();
    r.recommendations.push_back(rec);
  }
  for (const v1::StageTiming& t : p.timings()) r.timings.push_back({t.stage(), t.duration()});
  r.ego_motion_valid = p.valid().ego_motion();
  r.tracks_valid = p.valid().tracks();
  r.lanes_valid = p.valid().lanes();
  r.detections_valid = p.valid().detections();
  r.map_valid = p.valid().map();
  r.recommendations_valid = p.valid().recommendations();
  r.vehicles_valid = p.valid().vehicles();
  r.horizon_row_px = r.vehicles_valid ? p.horizon_row_px() : -1.0;  // an older server leaves it 0
  r.dropped_frames_total = p.dropped_frames_total();
  r.ego_speed = p.ego_speed();
  r.ego_yaw_rate = p.ego_yaw_rate();
  return r;
}

}  // namespace surround::server
