add_executable(conbe-test-talker talker_main.cpp)
target_link_libraries(conbe-test-talker PRIVATE conbe_runtime)
add_executable(conbe-test-listener listener_main.cpp)
target_link_libraries(conbe-test-listener PRIVATE conbe_runtime)
add_executable(conbe-test-mute-participant mute_participant_main.cpp)
target_link_libraries(conbe-test-mute-participant PRIVATE conbe_runtime)
target_include_directories(conbe-test-mute-participant PRIVATE ${CMAKE_SOURCE_DIR}/components/runtime/src)

conbe_add_gtest(runtime_integration_tests
  SOURCES type_roundtrip_test.cpp node_process_test.cpp two_hosts_test.cpp raw_topics_test.cpp ros_discovery_info_test.cpp
          unsubscribe_test.cpp pairing_test.cpp writer_wakeups_test.cpp
  LIBS conbe_runtime conbe_test_support
  LABELS integration)
add_dependencies(runtime_integration_tests conbe-test-talker conbe-test-listener conbe-test-mute-participant conbe-monitor)
conbe_test_needs(runtime_integration_tests conbe-record)  # NodeProcess.TheMonitorShowsWhatARecorderRecords
