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

// Reads one camera frame as BGR: decodes the still image, or decodes the video from its start up to
// video_frame_index (frame-exact, O(index)): for spot reads. Use CameraImageReader for a sequence.
Result<cv::Mat> load_camera_image(const CameraFrame& frame);

// Reads a drive's camera frames one after another (replay, HUD): a still image is decoded per call;
// a video stays open between calls and is decoded forward only, so reading frames in order costs
// one decode each. A frame behind the last one read (or in another video) reopens the video and
// decodes from its start: frame-exact for every codec, which seeking is not.
class CameraImageReader {
 public:
  CameraImageReader();
  ~CameraImageReader();
  CameraImageReader(CameraImageReader&&) noexcept;
  CameraImageReader& operator=(CameraImageReader&&) noexcept;

  // BGR image of `frame`. NOT_FOUND: the file or video cannot be opened; DATA_LOSS: it cannot be
  // decoded; OUT_OF_RANGE: the video ends before the frame.
  Result<cv::Mat> read(const CameraFrame& frame);

 private:
  struct Video;
  std::unique_ptr<Video> video_;
};

// The name a video takes in a drive's camera/ folder: "video.mp4" or "video.avi" by the extension of
// source_path (case-insensitive). Any other extension: INVALID_ARGUMENT, "'<source_path>' must end in
// .mp4 or .avi ...".
Result<std::string> drive_video_name(const std::string& source_path);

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
  // A video-backed camera instead of still images: set_video copies the video file (or, with
  // link = true, makes a symbolic link to its absolute path) to camera/video.mp4 or .avi (the
  // source's extension, case-insensitive; other extensions are INVALID_ARGUMENT), once, before any
  // frame; add_video_frame then lists the video's frame `frame_index` (from 0, increasing). A drive
  // holds still images or one video, never both: mixing them is FAILED_PRECONDITION.
  virtual Status set_video(const std::string& source_path, bool link) = 0;
  virtual Status add_video_frame(TimestampNs timestamp_ns, int frame_index) = 0;
  virtual Status add_can(const CanSample& sample) = 0;
  virtual Status add_scan(const ObjectScan& scan) = 0;
  virtual Status add_ground_truth(const GroundTruthFrame& frame) = 0;
  // Flushes and writes drive.json with the final duration.
  virtual Status close(double duration) = 0;
};

}  // namespace surround::drive
