conbe_add_gtest(install_deps_unit_tests
  SOURCES check_install_deps_test.cpp
  LIBS conbe_test_support
  LABELS unit)
