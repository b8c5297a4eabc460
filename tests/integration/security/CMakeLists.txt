conbe_add_gtest(security_integration_tests
  SOURCES security_test.cpp
  LIBS conbe_test_support
  LABELS integration)
conbe_test_needs(security_integration_tests conbe-keystore conbe-test-talker conbe-test-listener conbe-monitor)
