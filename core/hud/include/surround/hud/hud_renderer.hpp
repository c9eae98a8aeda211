// The HUD: one image per perception result, the camera view with the tracked objects and lanes
// drawn in, and beside it a bird's-eye panel of the surround (tracks, lanes, drivability cells,
// lane-change recommendations). Pure OpenCV; the server and the replay tool use it alike.
#pragma once

#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>
#include <optional>
#include <string>
#include <vector>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/config.hpp"
#include "surround/common/perception_result.hpp"
#include "surround/common/status.hpp"
#include "surround/drive/drive.hpp"

namespace surround::hud {

struct HudParams {
  int panel_width_px = 360;          // [px] width of the bird's-eye panel; its height is the camera view's
  double panel_range_ahead = 60.0;   // [m] shown ahead of the ego origin
  double panel_range_behind = 30.0;  // [m] shown behind the ego origin
  double panel_half_width = 12.0;    // [m] shown either side of the ego origin
  double grid_spacing = 10.0;        // [m] between the panel's grid lines
  int placeholder_width_px = 704;    // [px] camera view when there is neither an image nor a camera
  int placeholder_height_px = 480;   // [px]
  bool draw_boxes_3d = true;         // camera view: 3D boxes (true) or ground footprints (false)
  double box_height = 1.5;           // [m] of the drawn 3D boxes
  double lane_near = 3.0;            // [m] nearest distance at which lanes are projected into the image
  double lane_far = 60.0;            // [m] farthest
  double ego_width = 1.8;            // [m] of the ego car in the panel
  double ego_length = 4.5;           // [m]
  double ego_rear_overhang = 1.0;    // [m] from the rear axle (the ego origin) back to the bumper
  double velocity_arrow_time = 1.0;  // [s] a velocity arrow is as long as the distance covered in this time
  double box_fill_alpha = 0.25;      // opacity of the boxes' fill in the camera view, [0, 1]
  double cell_alpha = 0.45;          // opacity of the drivability cells, [0, 1]

  // OK, or the first field out of range, named.
  Status validate() const;
};

// Reads the keys above (same names) from a config section, e.g. `hud:` of deploy/config/*.yaml.
// Errors go to the reader; call finish() on its root.
void read_hud_params(ConfigReader& section, HudParams& params);

// The fixed colour (BGR) of a lane index (seed Fig. 5.2): ego lane 0 red, left -1 blue, right +1
// green, farther left <= -2 magenta, farther right >= +2 cyan; kLaneUnknown (and anything else)
// grey. Tracks and camera vehicles (PerceptionResult::vehicles, thick boxes) use it alike.
cv::Scalar lane_color(int lane_index);

// "a=+0.8 m/s^2 t=2.1 s" for a valid recommendation, "blocked" otherwise.
std::string recommendation_text(const Recommendation& recommendation);

class HudRenderer {
 public:
  // Without a camera nothing is projected into the camera view (only image polylines are drawn).
  HudRenderer(HudParams params, std::optional<camera::PinholeCamera> camera);

  // One BGR image of (camera view width + panel width) x camera view height. The camera view is
  // `camera_bgr` (8-bit BGR or grey); when it is empty, a dark placeholder of the camera's size
  // (or the placeholder size without camera). `truth`, when given, is outlined in the panel.
  cv::Mat render(const cv::Mat& camera_bgr, const PerceptionResult& result,
                 const std::vector<drive::VehicleTruth>* truth = nullptr) const;

  // The size of the camera view render() uses for this input.
  cv::Size camera_view_size(const cv::Mat& camera_bgr) const;
  // Where ego-frame ground point (x, z) [m] lands in render()'s output, in its panel [px].
  cv::Point2d panel_pixel(double x, double z, cv::Size camera_view) const;
  // Where ego-frame point (x, z, height) [m] lands in the camera view [px], accounting for an image
  // whose size differs from the calibration; nullopt without camera or behind it.
  std::optional<cv::Point2d> camera_pixel(double x, double z, double height, cv::Size camera_view) const;

  const HudParams& params() const { return params_; }

 private:
  void draw_camera_view(cv::Mat& view, const PerceptionResult& result) const;
  void draw_panel(cv::Mat& panel, const PerceptionResult& result, const std::vector<drive::VehicleTruth>* truth) const;
  void draw_header(cv::Mat& image, const PerceptionResult& result) const;
  void draw_timings(cv::Mat& view, const PerceptionResult& result) const;

  HudParams params_;
  std::optional<camera::PinholeCamera> camera_;
};

// Writes rendered frames to an MPEG-4 file (OpenCV's VideoWriter with fourcc 'mp4v').
class Mp4Writer {
 public:
  // Fails with a message naming the path when the file cannot be opened for writing.
  static Result<std::unique_ptr<Mp4Writer>> open(const std::string& path, double fps, cv::Size frame_size);
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  // Appends one 8-bit BGR (or grey) frame; a frame of another size is resized to the file's size.
  Status write(const cv::Mat& frame);
  // Finishes the file; later writes fail. Also done by the destructor.
  Status close();

  int frames_written() const { return frames_written_; }
  const std::string& path() const { return path_; }

 private:
  Mp4Writer(std::string path, cv::Size frame_size);
  std::string path_;
  cv::Size frame_size_;
  cv::VideoWriter writer_;
  int frames_written_ = 0;
  bool closed_ = false;
};

}  // namespace surround::hud
