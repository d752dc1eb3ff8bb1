#include <cmath>

#include <gtest/gtest.h>

#include <s2sim/scenarios/episode_log.h>
#include <s2sim/scenarios/scene.h>

#include "test_scenes.h"

namespace s2sim::scenarios {
namespace {

TEST(Scene, TypeAndCommandNames) {
  for (int i = 0; i < static_cast<int>(ObjectType::kNumTypes); ++i) {
    const auto type = static_cast<ObjectType>(i);
    EXPECT_EQ(parse_object_type(object_type_name(type)), type);
  }
  EXPECT_EQ(object_type_name(ObjectType::kCzoneSign), "czone_sign");
  EXPECT_FALSE(parse_object_type("car"));
  EXPECT_TRUE(is_agent(ObjectType::kBicycle));
  EXPECT_FALSE(is_agent(ObjectType::kBarrier));
  EXPECT_EQ(driving_command_name(DrivingCommand::kRight), "right");
  EXPECT_EQ(parse_driving_command("unknown"), DrivingCommand::kUnknown);
  EXPECT_FALSE(parse_driving_command("LEFT"));
}

TEST(Scene, Tokens) {
  EXPECT_TRUE(is_valid_token("0123456789abcdef"));
  EXPECT_FALSE(is_valid_token("0123456789ABCDEF"));
  EXPECT_FALSE(is_valid_token("0123456789abcde"));
  EXPECT_FALSE(is_valid_token("0123456789abcdeg"));
}

Scene turning_scene() {
  Scene s;
  // Ego on a circle of radius 20 m around the origin, CCW at 1 rad per 2 s.
  for (int i = 0; i < kNumSamples; ++i) {
    const double a = -1.0 + 0.05 * i;
    s.ego[static_cast<std::size_t>(i)] = {
        20.0 * std::cos(a), 20.0 * std::sin(a), a + 1.5707963267948966, 10.0, 0.0, 0.0, 5.0};
  }
  return s;
}

TEST(Scene, HumanFutureIsRelativeToTheT0RearAxle) {
  const Scene s = turning_scene();
  const auto future = human_future(s);
  // Pose k (0.5 (k+1) s ahead) lies at angle 0.25 (k+1) further on the circle. In the t0 frame
  // (at angle a0, heading a0 + pi/2): x = R sin(da), y = R (1 - cos(da)), heading = da.
  for (int k = 0; k < kNumFuturePoses; ++k) {
    const double da = 0.25 * (k + 1);
    EXPECT_NEAR(future[static_cast<std::size_t>(k)].x, 20.0 * std::sin(da), 1e-12) << k;
    EXPECT_NEAR(future[static_cast<std::size_t>(k)].y, 20.0 * (1.0 - std::cos(da)), 1e-12) << k;
    EXPECT_NEAR(future[static_cast<std::size_t>(k)].heading, da, 1e-12) << k;
  }
}

TEST(Scene, HistoryFramesAt2Hz) {
  const Scene s = turning_scene();
  const auto history = ego_history_2hz(s);
  // Frames at -1.5, -1.0, -0.5, 0 s: angles -0.75, -0.5, -0.25, 0 relative to t0.
  for (int f = 0; f < kNumHistoryFrames; ++f) {
    const double da = -0.25 * (kNumHistoryFrames - 1 - f);
    const auto& frame = history[static_cast<std::size_t>(f)];
    EXPECT_NEAR(frame.pose_in_t0_frame.x, 20.0 * std::sin(da), 1e-12);
    EXPECT_NEAR(frame.pose_in_t0_frame.y, 20.0 * (1.0 - std::cos(da)), 1e-12);
    EXPECT_NEAR(frame.pose_in_t0_frame.heading, da, 1e-12);
    EXPECT_DOUBLE_EQ(frame.vx, 10.0);
    EXPECT_DOUBLE_EQ(frame.ay, 5.0);
  }
  EXPECT_DOUBLE_EQ(history[3].pose_in_t0_frame.x, 0.0);
  EXPECT_DOUBLE_EQ(history[3].pose_in_t0_frame.y, 0.0);
}

TEST(Scene, ObjectsAtSampleFollowPresence) {
  const Scene s = testing::make_scene(0, false);
  EXPECT_EQ(objects_at(s, 0).size(), 2u);  // pedestrian, cone (the car appears at sample 10)
  EXPECT_EQ(objects_at(s, 15).size(), 3u);
  const auto late = objects_at(s, 50);  // pedestrian gone at sample 40
  ASSERT_EQ(late.size(), 2u);
  EXPECT_EQ(late[0].track_index, 0u);
  EXPECT_EQ(late[0].type, ObjectType::kVehicle);
  EXPECT_DOUBLE_EQ(late[0].box.length, 4.6);
  EXPECT_DOUBLE_EQ(late[0].vx, -8.0);
  EXPECT_DOUBLE_EQ(late[0].vy, 2.5);
  EXPECT_EQ(late[1].type, ObjectType::kTrafficCone);
  EXPECT_EQ(sample_timestamp_us(s, 0), s.t0_us - 1'500'000);
  EXPECT_EQ(sample_timestamp_us(s, 65), s.t0_us + 5'000'000);
}

TEST(EpisodeLogOfScene, HoldsTheScenesSamplesAndAFiveSecondHorizon) {
  const Scene scene = testing::make_scene(1);
  const EpisodeLog log = episode_log_of_scene(scene);
  EXPECT_EQ(log.scene_token, scene.token);
  ASSERT_EQ(log.num_samples(), kNumSamples);
  EXPECT_NEAR(log.horizon_s(), 5.0, 1e-12);
  EXPECT_EQ(log.ego[40], scene.ego[40]);
  ASSERT_EQ(log.objects.size(), scene.objects.size());
  ASSERT_FALSE(log.objects.empty());
  EXPECT_EQ(log.objects[0].token, scene.objects[0].token);
  EXPECT_EQ(log.objects[0].samples.size(), std::size_t{kNumSamples});
  EXPECT_EQ(log.objects[0].samples[65], scene.objects[0].samples[65]);
  ASSERT_EQ(log.traffic_lights.size(), scene.traffic_lights.size());
  for (std::size_t t = 0; t < log.traffic_lights.size(); ++t) {
    for (int i = 0; i < kNumSamples; ++i) {
      EXPECT_EQ(log.traffic_lights[t].red[static_cast<std::size_t>(i)] != 0,
                scene.traffic_lights[t].red[static_cast<std::size_t>(i)]);
    }
  }
}

}  // namespace
}  // namespace s2sim::scenarios
