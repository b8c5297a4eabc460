if(TARGET conbe_bridge_lib)
  conbe_add_gtest(bridge_unit_tests SOURCES bridge_test.cpp framing_test.cpp LIBS conbe_bridge_lib LABELS unit)
endif()
