// The KITTI tracking benchmark's text files (devkit/readme.txt of the tracking devkit):
// label_02/<seq>.txt (objects per frame with track ids and 3D boxes), oxts/<seq>.txt (GPS/IMU,
// one line per frame at 10 Hz) and calib/<seq>.txt (projection matrices and rigid transforms).
//
//   auto seq = surround::datasets::read_kitti_sequence("/data/kitti-tracking", "0000");
//   if (!seq.ok()) return seq.status();   // "…/label_02/0000.txt line 7: column 14 (location x) = 'abc' is not a number"
//
// Every parser error is DATA_LOSS and names the file (or the origin string), the 1-based line and
// the column; a missing file is NOT_FOUND naming its path.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "surround/common/status.hpp"

namespace surround::datasets {

// One line of label_02/<seq>.txt (17 columns; an 18th, the score, only in result files).
struct KittiLabel {
  int frame = 0;                 // frame index within the sequence, from 0
  int track_id = -1;             // stable over the sequence; -1 for DontCare
  std::string type;              // Car, Van, Truck, Pedestrian, Person_sitting, Cyclist, Tram, Misc, DontCare
  int truncated = 0;             // 0, 1, 2 (tracking benchmark: an integer level); -1 for DontCare
  int occluded = 0;              // 0 visible, 1 partly, 2 largely occluded, 3 unknown; -1 for DontCare
  double alpha = 0.0;            // [rad] observation angle in [-pi, pi] (-10 for DontCare)
  Eigen::Vector4d bbox{0, 0, 0, 0};  // [px] left, top, right, bottom in the left colour image (0-based)
  double height = 0.0;           // [m] 3D box (-1 for DontCare)
  double width = 0.0;            // [m]
  double length = 0.0;           // [m]
  Eigen::Vector3d location{0, 0, 0};  // [m] centre of the box's BOTTOM face, rectified camera 0 frame:
                                      // x right, y down, z forward (-1000 for DontCare)
  double rotation_y = 0.0;       // [rad] yaw about the camera's y (down) axis; 0 = facing camera +x
  std::optional<double> score;   // result files only

  bool dont_care() const { return type == "DontCare"; }
};

// One line of oxts/<seq>.txt: 30 values; the ones Surround uses are named, all kept in `values`.
struct KittiOxts {
  double lat = 0.0;   // [deg]
  double lon = 0.0;   // [deg]
  double alt = 0.0;   // [m]
  double roll = 0.0;  // [rad]
  double pitch = 0.0; // [rad]
  double yaw = 0.0;   // [rad] heading, 0 = east, counter-clockwise positive
  double vf = 0.0;    // [m/s] forward velocity, parallel to the earth's surface
  double vl = 0.0;    // [m/s] leftward velocity
  double af = 0.0;    // [m/s^2] forward acceleration
  double wu = 0.0;    // [rad/s] angular rate about the upward axis: positive = turning LEFT
  std::vector<double> values;  // all 30 columns in file order (devkit dataformat.txt)
};

// calib/<seq>.txt (tracking: "P2:", "R_rect", "Tr_velo_cam", "Tr_imu_velo"; the object
// benchmark's "R0_rect:", "Tr_velo_to_cam:", "Tr_imu_to_velo:" are accepted too).
struct KittiCalib {
  Eigen::Matrix<double, 3, 4> p2 = Eigen::Matrix<double, 3, 4>::Zero();        // [px] rectified projection, left colour camera
  Eigen::Matrix3d r_rect = Eigen::Matrix3d::Identity();                         // camera 0 -> rectified camera 0
  Eigen::Matrix<double, 3, 4> tr_velo_cam = Eigen::Matrix<double, 3, 4>::Zero();  // [m] velodyne -> camera 0 (R | t)
  Eigen::Matrix<double, 3, 4> tr_imu_velo = Eigen::Matrix<double, 3, 4>::Zero();  // [m] IMU (OXTS) -> velodyne (R | t)
};

struct KittiSequence {
  std::string name;                 // e.g. "0000"
  std::vector<KittiLabel> labels;   // in file order (frames non-decreasing)
  std::vector<KittiOxts> oxts;      // one per frame; the sequence has oxts.size() frames
  KittiCalib calib;
  int frame_count() const { return static_cast<int>(oxts.size()); }
};

constexpr double kKittiFramePeriod = 0.1;  // [s] 10 Hz camera/lidar/OXTS

// Parsers of one file's text; `origin` names it in errors.
Result<std::vector<KittiLabel>> parse_kitti_labels(const std::string& text, const std::string& origin = "<labels>");
Result<std::vector<KittiOxts>> parse_kitti_oxts(const std::string& text, const std::string& origin = "<oxts>");
Result<KittiCalib> parse_kitti_calib(const std::string& text, const std::string& origin = "<calib>");

// Reads label_02/<name>.txt, oxts/<name>.txt and calib/<name>.txt under `root`. Also fails when a
// label's frame is at or past the number of OXTS lines, or frames go backwards in the labels.
Result<KittiSequence> read_kitti_sequence(const std::string& root, const std::string& name);

}  // namespace surround::datasets
