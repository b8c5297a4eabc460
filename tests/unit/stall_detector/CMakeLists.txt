conbe_add_gtest(stall_detector_unit_tests
  SOURCES frame_progress_test.cpp
  LIBS conbe_stall_detector
  LABELS unit)
