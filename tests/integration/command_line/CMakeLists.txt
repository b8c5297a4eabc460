# Every executable's command line (issue 11): it runs all of build/bin, so the top-level CMakeLists.txt
# makes it depend on every conbe-* executable.
conbe_add_gtest(command_line_integration_tests
  SOURCES command_line_test.cpp
  LIBS conbe_test_support yaml-cpp
  LABELS integration)
