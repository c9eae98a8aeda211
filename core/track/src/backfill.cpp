#include "surround/track/backfill.hpp"

#include <algorithm>
#include <set>

namespace surround::track {

std::vector<BackfillBox> TrackBackfill::update(std::int64_t frame, const std::vector<ImageTrack>& tracks,
                                               const std::vector<std::int32_t>& reported_ids) {
  const std::set<std::int32_t> reported(reported_ids.begin(), reported_ids.end());
  std::set<std::int32_t> live;
  std::vector<BackfillBox> out;
  for (const ImageTrack& t : tracks) {
    live.insert(t.id);
    History& h = history_[t.id];
    if (h.reported) continue;
    if (reported.count(t.id)) {
      h.reported = true;
      for (BackfillBox b : h.tentative) {
        b.score = t.score;
        out.push_back(b);
      }
      h.tentative.clear();
      h.tentative.shrink_to_fit();
      continue;
    }
    if (!t.confirmed) {
      BackfillBox b;
      b.frame = frame;
      b.id = t.id;
      b.left_px = t.left_px;
      b.top_px = t.top_px;
      b.width_px = t.width_px;
      b.height_px = t.height_px;
      h.tentative.push_back(b);
    }
  }
  std::erase_if(history_, [&](const auto& kv) { return !live.count(kv.first); });
  return out;
}

}  // namespace surround::track
