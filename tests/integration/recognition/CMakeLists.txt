conbe_add_gtest(recognition_integration_tests
  SOURCES replay_pipeline_test.cpp bad_input_test.cpp replay_modes_test.cpp
  LIBS conbe_runtime conbe_dataset conbe_test_support
  LABELS integration)
add_dependencies(recognition_integration_tests conbe-replay conbe-dopamine conbe-motivation conbe-camera conbe-vision)
