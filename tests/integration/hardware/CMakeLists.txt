conbe_add_gtest(test_hw_bus
  SOURCES test_hw_bus.cpp
  LIBS conbe_hw_dynamixel conbe_runtime conbe_test_support nlohmann_json::nlohmann_json
  LABELS integration)
