// Issue 4, fifth round: marking evidence accumulated along the road (marking_accumulator.hpp). A line seen a
// few metres per frame adds up over frames of driving; without odometry nothing is accumulated; an ego lane
// change moves the buffers with the boundaries; bad keys are rejected by name.
#include "surround/lane/marking_accumulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>
#include <random>
#include <string>

#include "surround/common/config.hpp"
#include "surround/lane/lane_params.hpp"
#include "surround/lane/lane_tracker.hpp"
#include "surround/lane/marking_classifier.hpp"

namespace surround::lane {
namespace {

constexpr double kSpeed = 15.0;     // [m/s]
constexpr double kDt = 0.04;        // [s] 25 Hz
constexpr int kFrames = 50;         // 2 s
constexpr double kMinResponse = 5;  // grey levels (filter.min_ridge_response)

// Whether the road is painted at road position s [m].
using Paint = std::function<bool(double s)>;
bool solid(double) { return true; }
bool dashed(double s) { return s - 12.0 * std::floor(s / 12.0) < 3.0; }  // 3 m dashes, 9 m gaps (US)

// One frame's profile as the tracker builds it: IPM rows z 29.95 .. 6.05 m (far to near, 0.1 m), observed only
// for z in [seen_from, seen_from + 3) m (the rest hidden or outside the image); paint ~40, bare road ~2 grey levels.
MarkingProfile frame_profile(const Paint& paint, double travelled, double seen_from, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, 2.0);
  MarkingProfile f;
  f.z_first = 29.95;
  f.step = -0.1;
  for (int i = 0; i < 240; ++i) {
    const double z = f.z_first + i * f.step;
    const bool seen = z >= seen_from && z < seen_from + 3.0;
    const double r = seen ? (paint(z + travelled) ? 40.0 : 2.0) + noise(rng) : 0.0;
    f.responses.push_back(static_cast<float>(std::max(0.0, r)));
    f.observed.push_back(seen ? 1 : 0);
  }
  return f;
}

// 240 samples z 6.05 .. 29.95 m near to far, all with one response, all observed (1) or none (0).
MarkingProfile uniform(float response, std::uint8_t observed) {
  MarkingProfile f;
  f.z_first = 6.05;
  f.step = 0.1;
  f.responses.assign(240, response);
  f.observed.assign(240, observed);
  return f;
}

struct Votes {
  int solid = 0, dashed = 0, abstained = 0, other = 0;
  MarkingType filtered = MarkingType::kNotDetected;
};

// Drives 2 s at 15 m/s over `paint`, seeing 3 m of it per frame, and votes every frame on the profile
// MarkingEvidence gives; `odometry` false: no measured speed. The vote filter starts at `start` (the type
// the boundary had before it became hidden).
Votes drive(const Paint& paint, bool odometry, MarkingType start = MarkingType::kNotDetected) {
  MarkingParams p;
  MarkingEvidence evidence;
  MarkingTypeFilter filter;
  if (start != MarkingType::kNotDetected) filter.update(start, p.smoothing);
  std::mt19937 rng(7);
  Votes v;
  for (int k = 0; k < kFrames; ++k) {
    evidence.advance(odometry && k > 0 ? std::optional<double>(kSpeed * kDt) : std::nullopt);
    const double travelled = kSpeed * kDt * k;
    const MarkingProfile frame = frame_profile(paint, travelled, 10.0, rng);
    const MarkingProfile& e = evidence.vote_profile(1, frame, p);
    const MarkingProfileFeatures f = profile_features(e, p, kMinResponse);
    const std::optional<MarkingType> vote = vote_marking(f, p, kMinResponse);
    if (!vote) {
      ++v.abstained;
      if (!filter.started()) filter.update(classify_marking(f, p, kMinResponse), p.smoothing);
      continue;
    }
    v.solid += *vote == MarkingType::kSolid;
    v.dashed += *vote == MarkingType::kDashed;
    v.other += *vote != MarkingType::kSolid && *vote != MarkingType::kDashed;
    filter.update(*vote, p.smoothing);
  }
  v.filtered = filter.current();
  return v;
}

TEST(MarkingAccumulator, SolidLineSeenThreeMetresPerFrameIsTypedSolidOnlyWithAccumulation) {
  // Per frame: 3 m observed < marking.min_observed_length, so no frame votes and a stale "dashed" stays.
  const Votes per_frame = drive(solid, false, MarkingType::kDashed);
  EXPECT_EQ(per_frame.abstained, kFrames);
  EXPECT_EQ(per_frame.filtered, MarkingType::kDashed);
  // Accumulated: after (8 - 3) / 0.6 ~ 9 frames 8 m of unbroken paint are on record, and every vote is solid.
  const Votes acc = drive(solid, true, MarkingType::kDashed);
  EXPECT_EQ(acc.dashed + acc.other, 0);
  EXPECT_GE(acc.solid, kFrames - 12);
  EXPECT_EQ(acc.filtered, MarkingType::kSolid);
}

TEST(MarkingAccumulator, DashedLineSeenThreeMetresPerFrameIsTypedDashed) {
  const Votes acc = drive(dashed, true, MarkingType::kSolid);
  EXPECT_EQ(acc.solid + acc.other, 0);
  EXPECT_GE(acc.dashed, kFrames - 15);
  EXPECT_EQ(acc.filtered, MarkingType::kDashed);
  // The per-frame rule cannot tell either.
  EXPECT_EQ(drive(dashed, false, MarkingType::kSolid).filtered, MarkingType::kSolid);
}

TEST(MarkingAccumulator, WithoutOdometryEachFrameVotesAloneAndTheBuffersEmpty) {
  MarkingParams p;
  MarkingEvidence evidence;
  std::mt19937 rng(3);
  for (int k = 0; k < 20; ++k) {  // 20 frames with odometry: ~14 m of paint on record
    evidence.advance(k > 0 ? std::optional<double>(kSpeed * kDt) : std::nullopt);
    evidence.vote_profile(2, frame_profile(solid, kSpeed * kDt * k, 10.0, rng), p);
  }
  ASSERT_TRUE(evidence.accumulating());
  // No measured speed (or dt <= 0): the frame's own profile comes back, as the same object.
  evidence.advance(std::nullopt);
  EXPECT_FALSE(evidence.accumulating());
  const MarkingProfile frame = frame_profile(solid, 20.0, 10.0, rng);
  EXPECT_EQ(&evidence.vote_profile(2, frame, p, kMinResponse), &frame);
  // And the old evidence is gone: odometry again starts from this frame's 3 m.
  evidence.advance(kSpeed * kDt);
  const MarkingProfile& e = evidence.vote_profile(2, frame_profile(solid, 20.6, 10.0, rng), p);
  const MarkingProfileFeatures f = profile_features(e, p, kMinResponse);
  EXPECT_NEAR(f.observed_length, 3.0, 0.15);
  EXPECT_FALSE(vote_marking(f, p, kMinResponse).has_value());
}

TEST(MarkingAccumulator, UnobservedSamplesKeepTheOlderObservation) {
  MarkingParams p;
  MarkingAccumulator acc;
  const MarkingProfile seen = uniform(40.0f, 1);
  acc.add(0.0, seen, p);
  const MarkingProfile hidden = uniform(0.0f, 0);
  acc.add(0.0, hidden, p);
  MarkingProfile out;
  acc.profile(0.0, 29.95, p, out);
  ASSERT_EQ(out.responses.size(), 300u);  // marking.accumulate_length 30 m at 0.1 m
  int observed = 0;
  for (std::size_t i = 0; i < out.responses.size(); ++i) {
    if (!out.observed[i]) continue;
    ++observed;
    EXPECT_FLOAT_EQ(out.responses[i], 40.0f);
  }
  EXPECT_NEAR(observed, 240, 1);
  // A newer observation of the same road replaces it (the newest wins).
  const MarkingProfile bare = uniform(1.0f, 1);
  acc.add(0.0, bare, p);
  acc.profile(0.0, 29.95, p, out);
  for (std::size_t i = 0; i < out.responses.size(); ++i) {
    if (out.observed[i]) {
      EXPECT_FLOAT_EQ(out.responses[i], 1.0f);
    }
  }
}

TEST(MarkingAccumulator, SamplesAtTheEdgeOfAnUnobservedStretchOrOutsideTheFilterSupportAreNotWritten) {
  MarkingParams p;
  MarkingAccumulator acc;
  MarkingProfile f = uniform(40.0f, 0);
  for (int i = 40; i < 140; ++i) f.observed[i] = 1;  // z 10.05 .. 19.95 observed
  f.clean.assign(240, 1);
  f.clean[100] = 0;  // z 16.05: the filter's support leaves the IPM there
  acc.add(0.0, f, p, 5);
  MarkingProfile out;
  acc.profile(0.0, 29.95, p, out);
  auto on_record = [&](double z) { return out.observed[static_cast<std::size_t>(std::lround((z - out.z_first) / 0.1))] != 0; };
  EXPECT_FALSE(on_record(10.05));  // within 5 samples of the unobserved stretch
  EXPECT_FALSE(on_record(10.45));
  EXPECT_TRUE(on_record(10.55));
  EXPECT_TRUE(on_record(15.95));
  EXPECT_FALSE(on_record(16.05));
  EXPECT_TRUE(on_record(19.45));
  EXPECT_FALSE(on_record(19.55));
  EXPECT_FALSE(on_record(25.05));  // never observed
}

TEST(MarkingAccumulator, EvidenceOlderThanTheBufferIsForgotten) {
  MarkingParams p;
  MarkingAccumulator acc;
  const MarkingProfile seen = uniform(40.0f, 1);
  acc.add(0.0, seen, p);
  MarkingProfile out;
  acc.profile(100.0, 29.95, p, out);  // 100 m later: the window is s in (100, 130], the paint was at s 6-30
  for (std::uint8_t o : out.observed) EXPECT_EQ(o, 0);
  acc.profile(20.0, 29.95, p, out);  // window (20, 50]: s 20-30 is on record, 10 m
  int observed = 0;
  for (std::uint8_t o : out.observed) observed += o;
  EXPECT_NEAR(observed, 100, 1);
}

TEST(MarkingAccumulator, EgoLaneChangeMovesTheBuffersWithTheBoundaries) {
  MarkingParams p;
  MarkingEvidence evidence;
  std::mt19937 rng(5);
  // Slot 2 (ego right) sees a solid line, slot 3 (right of right) a dashed one, 3 m per frame for 2 s.
  for (int k = 0; k < kFrames; ++k) {
    evidence.advance(k > 0 ? std::optional<double>(kSpeed * kDt) : std::nullopt);
    evidence.vote_profile(2, frame_profile(solid, kSpeed * kDt * k, 10.0, rng), p);
    evidence.vote_profile(3, frame_profile(dashed, kSpeed * kDt * k, 10.0, rng), p);
  }
  // Into the right lane: the old ego right is now the ego left, the old right of right the ego right.
  evidence.shift(+1);
  const double travelled = kSpeed * kDt * kFrames;
  auto vote_after = [&](int slot) {
    evidence.advance(0.0);
    MarkingProfile nothing = frame_profile(solid, travelled, 100.0, rng);  // nothing observed this frame
    const MarkingProfile& e = evidence.vote_profile(slot, nothing, p);
    return vote_marking(profile_features(e, p, kMinResponse), p, kMinResponse);
  };
  EXPECT_EQ(vote_after(1), MarkingType::kSolid);
  EXPECT_EQ(vote_after(2), MarkingType::kDashed);
  EXPECT_FALSE(vote_after(3).has_value());  // a new outer boundary starts without evidence
  // And back into the left lane.
  evidence.shift(-1);
  EXPECT_EQ(vote_after(2), MarkingType::kSolid);
  EXPECT_EQ(vote_after(3), MarkingType::kDashed);
  EXPECT_FALSE(vote_after(0).has_value());
}

TEST(MarkingAccumulator, KeysAreReadAndABadValueIsRejectedNamingTheKey) {
  auto cfg = ConfigReader::from_string(
      "lane:\n  marking:\n    accumulate: false\n    accumulate_length: 50\n    accumulate_bin: 0.2\n");
  ASSERT_TRUE(cfg.ok());
  auto p = load_lane_params(cfg->section("lane"));
  ASSERT_TRUE(p.ok()) << p.status().to_string();
  EXPECT_TRUE(cfg->finish().ok());
  EXPECT_FALSE(p->marking.accumulate);
  EXPECT_DOUBLE_EQ(p->marking.accumulate_length, 50.0);
  EXPECT_DOUBLE_EQ(p->marking.accumulate_bin, 0.2);
  for (const auto& [yaml, key] : {std::pair<std::string, std::string>{"accumulate_bin: 0", "lane.marking.accumulate_bin"},
                                  {"accumulate_bin: 2", "lane.marking.accumulate_bin"},
                                  {"accumulate_length: 0", "lane.marking.accumulate_length"},
                                  {"accumulate_length: 10", "lane.marking.accumulate_length"},  // < the 24 m view
                                  {"accumulate: 3", "lane.marking.accumulate"}}) {
    auto bad = ConfigReader::from_string("lane:\n  marking:\n    " + yaml + "\n");
    ASSERT_TRUE(bad.ok());
    auto q = load_lane_params(bad->section("lane"));
    ASSERT_FALSE(q.ok()) << yaml;
    EXPECT_NE(q.status().message().find(key), std::string::npos) << q.status().message();
  }
  // Parameters built in code are checked by the tracker.
  LaneParams lp;
  lp.marking.accumulate_bin = 0.0;
  auto t = LaneTracker::create(lp, std::nullopt);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("lane.marking.accumulate_bin"), std::string::npos) << t.status().message();
  lp = LaneParams{};
  lp.marking.accumulate_length = 12.0;
  t = LaneTracker::create(lp, std::nullopt);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.status().message().find("lane.marking.accumulate_length"), std::string::npos) << t.status().message();
}

}  // namespace
}  // namespace surround::lane
