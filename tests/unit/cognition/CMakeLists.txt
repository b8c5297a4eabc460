conbe_add_gtest(cognition_som_test SOURCES som_test.cpp map_file_test.cpp LIBS conbe_som LABELS unit)
conbe_add_gtest(cognition_test SOURCES cognition_test.cpp LIBS conbe_cognition LABELS unit)
