surround_test(track_test
  SOURCES image_tracker_test.cpp particle_image_tracker_test.cpp backfill_test.cpp part_observation_test.cpp
  DEPS surround::track)
