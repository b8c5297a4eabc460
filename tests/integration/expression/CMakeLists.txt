# conbe-emotion and conbe-behavior as real processes over DDS.
conbe_add_gtest(expression_integration_tests
  SOURCES expression_process_test.cpp
  LIBS conbe_behavior_config conbe_emotion_config conbe_runtime conbe_test_support
  LABELS integration)
add_dependencies(expression_integration_tests conbe-emotion conbe-behavior)
