conbe_add_gtest(runtime_unit_tests
  SOURCES parameters_test.cpp dds_config_test.cpp time_test.cpp period_stats_test.cpp ros2msg_test.cpp sequence_gaps_test.cpp
          throttled_log_test.cpp zombie_port_guard_test.cpp latency_window_test.cpp log_test.cpp
          executor_test.cpp discovery_graph_test.cpp heartbeat_test.cpp parameters_message_test.cpp
          node_command_line_test.cpp stop_test.cpp pairing_watch_test.cpp pairing_gate_test.cpp topic_filter_test.cpp
  LIBS conbe_runtime conbe_monitor_lib conbe_test_support
  LABELS unit)
# The runtime's parts alone (executor, discovery records, heartbeat, command line, stop): their
# headers are private to the runtime.
target_include_directories(runtime_unit_tests PRIVATE ${CMAKE_SOURCE_DIR}/components/runtime/src)
