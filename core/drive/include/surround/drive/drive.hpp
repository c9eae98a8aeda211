// A drive on disk: the format surround-sim writes and surround-replay reads.
// The format itself is specified in docs/drive_format.md.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/status.hpp"
#include "surround/common/types.hpp"

namespace surround::drive {

constexpr int kDriveFormatVersion = 1;

struct DriveInfo {
  int format_version = kDriveFormatVersion;
  std::string name;            // free text
  std::string source;          // "synthetic" or "recorded"
  std::string preset;          // synthetic only: free-flow, dense, merge, urban
  std::uint64_t seed = 0;      // synthetic only
  double duration = 0.0;       // [s]
  int lane_count = 0;          // synthetic only: lanes of the main road
};

struct CameraFrame {
  TimestampNs timestamp_ns = 0;  // [ns]
  std::string image_path;        // absolute path of the encoded image (JPEG/PNG), or of the video
  std::string camera_id = "front";
  int video_frame_index = -1;    // index of the frame in the video at image_path, from 0; -1 = a still image
};

// Where a vehicle appears in the camera image as rendered (synthetic drives with a camera): the
// projection of its 3D box, clipped in front of the camera and to the image, and the share of its
// silhouette that is seen: not covered by nearer vehicles and not beyond the image edge.
struct ImageBoxTruth {
  double left_px = 0.0;           // [px] column of the box's left edge, 0 = the image's left edge
  double top_px = 0.0;            // [px] row of the box's top edge, 0 = the image's top edge
  double width_px = 0.0;          // [px] > 0
  double height_px = 0.0;         // [px] > 0
  double visible_fraction = 1.0;  // [-] in [0, 1]; 0 = hidden behind nearer vehicles or outside the image
};

// One vehicle of the ground truth, in the ego frame at the frame's timestamp.
struct VehicleTruth {
  std::int32_t id = 0;             // stable over the drive
  Eigen::Vector2d position{0, 0};  // [m] centre (x, z)
  Eigen::Vector2d velocity{0, 0};  // [m/s] over ground, expressed in the ego frame
  double width = 1.8;              // [m]
  double length = 4.5;             // [m]
  double heading = 0.0;            // [rad] relative to ego forward, CCW positive
  double acceleration = 0.0;       // [m/s^2] along its heading
  int lane_index = 0;              // relative to the ego lane: 0 same, -1 left, +1 right
  ObjectClass object_class = ObjectClass::kCar;
  // Set only for vehicles at least partly in the image and in front of the camera.
  std::optional<ImageBoxTruth> image_box;
};

struct EgoTruth {
  Eigen::Vector2d world_position{0, 0};  // [m] in the road's world frame (east, north)
  double world_heading = 0.0;            // [rad] CCW from the world x axis
  double speed = 0.0;                    // [m/s]
  double acceleration = 0.0;             // [m/s^2]
  double yaw_rate = 0.0;                 // [rad/s] positive left
  double station = 0.0;                  // [m] arc length along the road
  int lane = 0;                          // absolute lane number, 0 = leftmost lane of the road
  double lateral_in_lane = 0.0;          // [m] offset from the lane centre, right positive
};

struct GroundTruthFrame {
  TimestampNs timestamp_ns = 0;             // [ns]
  EgoTruth ego;
  std::vector<VehicleTruth> vehicles;
  std::vector<LaneBoundary> boundaries;     // the up-to-four boundaries around the ego lane
};

struct Drive {
  std::string directory;
  DriveInfo info;
  std::optional<camera::PinholeCamera> camera;   // from calibration.yaml, when present
  std::vector<CameraFrame> camera_frames;        // sorted by time
  std::vector<CanSample> can;                    // sorted by time
  std::vector<ObjectScan> scans;                 // radar and lidar, sorted by time
  std::vector<GroundTruthFrame> ground_truth;    // sorted by time; empty for recorded drives
};

// Reads a drive directory. Every error names the file, the line and what was wrong, e.g.
//   "drive '/data/d1': can.jsonl line 12: 'speed' is NaN".
Result<Drive> read_drive(const std::string& directory);

// Reads one camera frame as BGR: decodes the still image, or seeks the video to video_frame_index.
Result<cv::Mat> load_camera_image(const CameraFrame& frame);

// Writes a drive incrementally (a long drive never sits in memory whole): each add_* appends one
// line to its open file, images are encoded at once. Refuses a directory that already holds a
// drive.json, non-finite values and timestamps that go backwards within a stream, so everything
// it writes read_drive() accepts.
class DriveWriter {
 public:
  static Result<std::unique_ptr<DriveWriter>> create(const std::string& directory, const DriveInfo& info,
                                                     const std::optional<camera::PinholeCamera>& camera);
  virtual ~DriveWriter() = default;
  // Encodes the BGR image as JPEG (quality 90) under camera/.
  virtual Status add_camera_frame(TimestampNs timestamp_ns, const cv::Mat& bgr) = 0;
  virtual Status add_can(const CanSample& sample) = 0;
  virtual Status add_scan(const ObjectScan& scan) = 0;
  virtual Status add_ground_truth(const GroundTruthFrame& frame) = 0;
  // Flushes and writes drive.json with the final duration.
  virtual Status close(double duration) = 0;
};

}  // namespace surround::drive
