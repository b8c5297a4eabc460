conbe_add_gtest(runtime_integration_tests
  SOURCES type_roundtrip_test.cpp node_process_test.cpp
  LIBS conbe_runtime conbe_test_support
  LABELS integration)
