# Every executable's command line (issue 11): it runs all of build/bin, so the top-level CMakeLists.txt
# makes it depend on every conbe-* executable.
conbe_add_gtest(command_line_integration_tests
  SOURCES command_line_test.cpp
  LIBS conbe_test_support yaml-cpp
  LABELS integration)

# conbe-mcap cat's topic names and its exit code for a topic with no message.
if(TARGET conbe-mcap)
  conbe_add_gtest(mcap_cat_integration_tests
    SOURCES mcap_cat_test.cpp
    LIBS conbe_mcap conbe_runtime conbe_test_support
    LABELS integration)
  conbe_test_needs(mcap_cat_integration_tests conbe-mcap)
endif()
