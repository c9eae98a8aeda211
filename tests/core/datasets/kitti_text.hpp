// Hand-written KITTI tracking text for the tests (made-up values in the devkit's formats).
#pragma once

#include <cstdio>
#include <string>

namespace surround::datasets::testing {

// One label line: frame, id, type, 2D box, 3D box (h w l, location x y z, rotation_y).
inline std::string label_line(int frame, int id, const std::string& type, double x, double y, double z, double ry,
                              double h = 1.5, double w = 1.8, double l = 4.2) {
  char b[512];
  std::snprintf(b, sizeof b, "%d %d %s 0 0 -1.5 100.0 150.0 200.0 250.0 %.6f %.6f %.6f %.6f %.6f %.6f %.6f\n", frame, id,
                type.c_str(), h, w, l, x, y, z, ry);
  return b;
}

inline std::string dont_care_line(int frame, double left, double top, double right, double bottom) {
  char b[512];
  std::snprintf(b, sizeof b,
                "%d -1 DontCare -1 -1 -10.000000 %.2f %.2f %.2f %.2f -1000.000000 -1000.000000 -1000.000000 "
                "-10.000000 -1.000000 -1.000000 -1.000000\n",
                frame, left, top, right, bottom);
  return b;
}

// 30 OXTS values: lat, lon, yaw, vf, af, wu set, the rest 0 (accuracy/status fields small integers).
inline std::string oxts_line(double lat, double lon, double yaw, double vf, double wu, double af = 0.0) {
  char b[1024];
  std::snprintf(b, sizeof b,
                "%.10f %.10f 100.0 0.0 0.0 %.6f 0.0 0.0 %.6f 0.0 0.0 0.0 0.0 9.81 %.6f 0.0 9.81 0.0 0.0 %.6f 0.0 0.0 "
                "%.6f 0.1 0.1 4 10 4 4 0\n",
                lat, lon, yaw, vf, af, wu, wu);
  return b;
}

// A calibration whose axes are exactly KITTI's (velodyne x fwd y left z up -> camera x right y down
// z fwd), with the IMU 0.81 m behind, 0.32 m left of and 0.80 m below the velodyne, and the
// camera 0.27 m ahead of and 0.08 m below it: the ego origin (below the IMU) is then 1.08 m behind
// and 0.32 m left of the camera.
inline std::string calib_text(bool with_offsets = true) {
  const double tx = 0.0, ty = with_offsets ? -0.08 : 0.0, tz = with_offsets ? -0.27 : 0.0;
  const double ix = with_offsets ? -0.81 : 0.0, iy = with_offsets ? 0.32 : 0.0, iz = with_offsets ? -0.80 : 0.0;
  char b[2048];
  std::snprintf(b, sizeof b,
                "P0: 700 0 600 0 0 700 180 0 0 0 1 0\n"
                "P1: 700 0 600 -380 0 700 180 0 0 0 1 0\n"
                "P2: 700 0 600 0 0 700 180 0 0 0 1 0\n"
                "P3: 700 0 600 -380 0 700 180 0 0 0 1 0\n"
                "R_rect 1 0 0 0 1 0 0 0 1\n"
                "Tr_velo_cam 0 -1 0 %.3f 0 0 -1 %.3f 1 0 0 %.3f\n"
                "Tr_imu_velo 1 0 0 %.3f 0 1 0 %.3f 0 0 1 %.3f\n",
                tx, ty, tz, ix, iy, iz);
  return b;
}

}  // namespace surround::datasets::testing
