if(TARGET conbe_record)
  conbe_add_gtest(record_unit_tests
    SOURCES frame_stamp_test.cpp recording_test.cpp
    LIBS conbe_record conbe_runtime
    LABELS unit)
endif()
