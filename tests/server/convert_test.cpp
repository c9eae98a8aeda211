// The proto <-> core conversion of PerceptionResult (server/convert.cpp), for the fields of the
// integration stage.
#include <gtest/gtest.h>

#include "convert.hpp"

namespace surround::server {
namespace {

PerceptionResult with_vehicles() {
  PerceptionResult r;
  r.vehicles_valid = true;
  r.horizon_row_px = 228.5;
  ImageVehicle a;
  a.track_id = 7;
  a.left_px = 300;
  a.top_px = 220;
  a.width_px = 40;
  a.height_px = 30;
  a.score = 0.9;
  a.missed_frames = 2;
  a.has_ground_position = true;
  a.ground_position = {-3.7, 24.0};
  a.lane_index = -1;
  a.fused_track_id = 12;
  ImageVehicle b;  // above the camera's horizon: no ground position, lane unknown
  b.track_id = 8;
  b.lane_index = kLaneUnknown;
  r.vehicles = {a, b};
  return r;
}

TEST(Convert, ImageVehiclesRoundTrip) {
  const PerceptionResult r = with_vehicles();
  v1::PerceptionResult proto;
  result_to_proto(r, &proto);
  ASSERT_EQ(proto.vehicles_size(), 2);
  EXPECT_TRUE(proto.valid().vehicles());
  EXPECT_EQ(proto.vehicles(0).lane_index(), -1);
  EXPECT_FALSE(proto.vehicles(1).has_ground_position());
  const PerceptionResult back = result_from_proto(proto);
  EXPECT_TRUE(back.vehicles_valid);
  EXPECT_DOUBLE_EQ(back.horizon_row_px, 228.5);
  ASSERT_EQ(back.vehicles.size(), 2u);
  const ImageVehicle& a = back.vehicles[0];
  EXPECT_EQ(a.track_id, 7);
  EXPECT_DOUBLE_EQ(a.left_px, 300);
  EXPECT_DOUBLE_EQ(a.top_px, 220);
  EXPECT_DOUBLE_EQ(a.width_px, 40);
  EXPECT_DOUBLE_EQ(a.height_px, 30);
  EXPECT_DOUBLE_EQ(a.score, 0.9);
  EXPECT_EQ(a.missed_frames, 2);
  EXPECT_TRUE(a.has_ground_position);
  EXPECT_DOUBLE_EQ(a.ground_position.x(), -3.7);
  EXPECT_DOUBLE_EQ(a.ground_position.y(), 24.0);
  EXPECT_EQ(a.lane_index, -1);
  EXPECT_EQ(a.fused_track_id, 12);
  EXPECT_EQ(back.vehicles[1].lane_index, kLaneUnknown);
  EXPECT_FALSE(back.vehicles[1].has_ground_position);
  EXPECT_EQ(back.vehicles[1].fused_track_id, -1);
}

TEST(Convert, AResultWithoutVehiclesHasNoHorizon) {
  v1::PerceptionResult proto;  // e.g. from a server before the integration stage: fields unset
  const PerceptionResult back = result_from_proto(proto);
  EXPECT_FALSE(back.vehicles_valid);
  EXPECT_TRUE(back.vehicles.empty());
  EXPECT_DOUBLE_EQ(back.horizon_row_px, -1.0);
}

}  // namespace
}  // namespace surround::server
