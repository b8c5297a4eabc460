conbe_add_gtest(interface_integration_tests
  SOURCES declared_topics_test.cpp
  LIBS conbe_runtime conbe_process conbe_test_support
  LABELS integration)
add_dependencies(interface_integration_tests conbe-dopamine conbe-motivation conbe-camera conbe-replay conbe-monitor conbe-motion)
