conbe_add_gtest(recognition_dopamine_unit_tests
  SOURCES second_order_test.cpp dopamine_model_test.cpp motivation_test.cpp
  LIBS conbe_dopamine conbe_motivation
  LABELS unit)
conbe_add_gtest(recognition_vision_unit_tests
  SOURCES vision_test.cpp vision_truth_test.cpp dataset_test.cpp ffmpeg_video_test.cpp recognition_chain_test.cpp
          opencv_threads_test.cpp
  LIBS conbe_vision conbe_dataset conbe_test_recognition conbe_test_support
  LABELS unit)
