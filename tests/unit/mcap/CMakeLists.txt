if(TARGET conbe_mcap)
  conbe_add_gtest(mcap_unit_tests
    SOURCES mcap_round_trip_test.cpp mcap_bad_input_test.cpp mcap_recover_test.cpp ros2msg_syntax_test.cpp
    LIBS conbe_mcap
    LABELS unit)
endif()
if(CONBE_FUZZ_MCAP_READER)
  add_test(NAME fuzz_mcap_reader COMMAND ${CONBE_FUZZ_MCAP_READER} -max_total_time=20 -rss_limit_mb=1024 -seed=1)
  set_tests_properties(fuzz_mcap_reader PROPERTIES LABELS fuzz TIMEOUT 120)
endif()
