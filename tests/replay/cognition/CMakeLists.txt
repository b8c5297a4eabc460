conbe_add_gtest(cognition_chain_test
  SOURCES cognition_chain_test.cpp
  LIBS conbe_cognition_params conbe_test_recognition
  LABELS replay)
