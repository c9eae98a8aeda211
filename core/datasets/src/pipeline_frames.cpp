#include "surround/datasets/pipeline_frames.hpp"

namespace surround::datasets {

std::vector<pipeline::FrameInput> pipeline_frames(const drive::Drive& drive, const std::vector<TimestampNs>& times) {
  std::vector<pipeline::FrameInput> frames;
  frames.reserve(times.size());
  std::size_t c = 0, s = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    pipeline::FrameInput f;
    f.frame_index = i;
    f.timestamp_ns = times[i];
    while (c < drive.can.size() && drive.can[c].timestamp_ns <= times[i]) f.can.push_back(drive.can[c++]);
    while (s < drive.scans.size() && drive.scans[s].timestamp_ns <= times[i]) f.scans.push_back(drive.scans[s++]);
    frames.push_back(std::move(f));
  }
  return frames;
}

}  // namespace surround::datasets
