conbe_add_gtest(launch_integration_tests
  SOURCES launch_test.cpp
  LIBS conbe_launch conbe_test_support
  LABELS integration)
add_dependencies(launch_integration_tests conbe-launch conbe-test-talker conbe-test-listener)
