conbe_add_gtest(cognition_integration_test
  SOURCES cognition_process_test.cpp
  LIBS conbe_cognition_params conbe_test_support nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(cognition_integration_test conbe-cognition conbe-som)
