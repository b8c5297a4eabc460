conbe_add_gtest(replay_unit_tests
  SOURCES stream_position_test.cpp decode_ahead_test.cpp
  LIBS conbe_replay conbe_test_support
  LABELS unit)
