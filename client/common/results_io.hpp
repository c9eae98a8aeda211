// Results files: JSON lines (one surround.v1.PerceptionResult per line, protobuf's canonical
// JSON mapping with the .proto field names) and MOTChallenge track files.
#pragma once

#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "surround/camera/pinhole_camera.hpp"
#include "surround/common/status.hpp"
#include "surround/v1/result.pb.h"

namespace surround::client {

std::string result_to_json_line(const v1::PerceptionResult& result);
Result<v1::PerceptionResult> result_from_json_line(const std::string& line);
// Reads a whole .jsonl file; an error names the line.
Result<std::vector<v1::PerceptionResult>> read_results_jsonl(const std::string& path);

// MOTChallenge lines for one result: frame (1-based), id, bb_left, bb_top, bb_width, bb_height
// (the track's 3D box projected into the camera, or -1 without a camera or when it is behind it),
// conf (1), then x [m], z [m] in the ego frame and -1.
std::vector<std::string> motchallenge_lines(const v1::PerceptionResult& result,
                                            const std::optional<camera::PinholeCamera>& camera);

}  // namespace surround::client
