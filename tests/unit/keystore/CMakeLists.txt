conbe_add_gtest(keystore_unit_tests
  SOURCES policy_test.cpp
  LIBS conbe_keystore conbe_test_support
  LABELS unit)
