#include "results_io.hpp"

#include <cmath>
#include <cstdio>

#include <google/protobuf/util/json_util.h>

namespace surround::client {

std::string result_to_json_line(const v1::PerceptionResult& result) {
  google::protobuf::util::JsonPrintOptions options;
  options.add_whitespace = false;
  options.always_print_primitive_fields = true;
  options.preserve_proto_field_names = true;
  std::string out;
  auto status = google::protobuf::util::MessageToJsonString(result, &out, options);
  if (!status.ok()) return "{}";
  return out;
}

Result<v1::PerceptionResult> result_from_json_line(const std::string& line) {
  v1::PerceptionResult r;
  google::protobuf::util::JsonParseOptions options;
  options.ignore_unknown_fields = true;  // newer servers may add fields
  auto status = google::protobuf::util::JsonStringToMessage(line, &r, options);
  if (!status.ok()) {
    std::string why(status.message());
    why = why.substr(0, why.find('\n'));  // the parser adds the offending text on further lines
    return data_loss("not a PerceptionResult: " + why);
  }
  return r;
}

Result<std::vector<v1::PerceptionResult>> read_results_jsonl(const std::string& path) {
  std::ifstream in(path);
  if (!in) return not_found("cannot open results file '" + path + "'");
  std::vector<v1::PerceptionResult> out;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    auto r = result_from_json_line(line);
    if (!r.ok()) return r.status().with_context(path + " line " + std::to_string(n));
    out.push_back(std::move(r).value());
  }
  return out;
}

std::vector<std::string> motchallenge_lines(const v1::PerceptionResult& result,
                                            const std::optional<camera::PinholeCamera>& camera) {
  std::vector<std::string> lines;
  if (result.dropped()) return lines;
  constexpr double kBoxHeight = 1.5;  // [m] assumed object height for the image box
  for (const v1::TrackedObject& t : result.tracks()) {
    double left = -1, top = -1, width = -1, height = -1;
    if (camera) {
      const double c = std::cos(t.heading()), s = std::sin(t.heading());
      double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
      bool visible = true;
      for (double dl : {-0.5, 0.5}) {
        for (double dw : {-0.5, 0.5}) {
          // Heading rotates the object's forward axis (0, 1) to (-sin, cos).
          const double x = t.position().x() + dw * t.width() * c - dl * t.length() * s;
          const double z = t.position().z() + dw * t.width() * s + dl * t.length() * c;
          for (double h : {0.0, kBoxHeight}) {
            auto px = camera->project(x, z, h);
            if (!px) {
              visible = false;
              continue;
            }
            u0 = std::min(u0, px->x()), u1 = std::max(u1, px->x());
            v0 = std::min(v0, px->y()), v1 = std::max(v1, px->y());
          }
        }
      }
      const auto& in = camera->intrinsics();
      if (visible) {
        u0 = std::clamp(u0, 0.0, double(in.width_px)), u1 = std::clamp(u1, 0.0, double(in.width_px));
        v0 = std::clamp(v0, 0.0, double(in.height_px)), v1 = std::clamp(v1, 0.0, double(in.height_px));
        if (u1 - u0 >= 1 && v1 - v0 >= 1) left = u0, top = v0, width = u1 - u0, height = v1 - v0;
      }
    }
    char buf[256];
    std::snprintf(buf, sizeof buf, "%llu,%u,%.2f,%.2f,%.2f,%.2f,1,%.3f,%.3f,-1",
                  static_cast<unsigned long long>(result.frame_index() + 1), t.track_id(), left, top, width, height,
                  t.position().x(), t.position().z());
    lines.emplace_back(buf);
  }
  return lines;
}

}  // namespace surround::client
