// A drive's CAN samples and object scans grouped into the pipeline's input frames, for running
// core/pipeline in process over a recorded log (the in-process twin of what surround-replay streams).
#pragma once

#include <vector>

#include "surround/drive/drive.hpp"
#include "surround/pipeline/pipeline.hpp"

namespace surround::datasets {

// Frame i (frame_index i, timestamp times[i]) holds every CAN sample and scan with time in
// (times[i-1], times[i]]; the first frame everything up to times[0]. Records after the last time
// are left out. `times` must be non-decreasing. No camera.
std::vector<pipeline::FrameInput> pipeline_frames(const drive::Drive& drive, const std::vector<TimestampNs>& times);

}  // namespace surround::datasets
