# The sim robot recorded by conbe-record on condition 1 (issue 15): counts per channel, stamps,
# metadata, a second recorder SIGKILLed mid-run then recovered, the recording played back by
# conbe-replay --all to a third recorder, and the robot recomputing it from its inputs (replay
# --inputs in lockstep, record:=true) bit for bit. The recordings it leaves in
# build/recordings are what tests/js reads with Foxglove's MCAP library (the mcap_recording fixture),
# so it is one ctest test (not one per gtest case) that sets that fixture up.
if(TARGET conbe-record AND TARGET conbe-mcap AND TARGET conbe-replay)
  add_executable(record_replay_tests record_replay_test.cpp)
  target_link_libraries(record_replay_tests PRIVATE conbe_mcap conbe_record conbe_runtime conbe_test_support GTest::gtest_main)
  set_target_properties(record_replay_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(record_replay_tests PRIVATE
    CONBE_BIN_DIR="${CMAKE_BINARY_DIR}/bin" CONBE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CONBE_BUILD_DIR="${CMAKE_BINARY_DIR}")
  add_test(NAME RecordReplay.SimRobotRecordedRecoveredAndPlayedBack COMMAND record_replay_tests)
  set_tests_properties(RecordReplay.SimRobotRecordedRecoveredAndPlayedBack PROPERTIES
    LABELS replay TIMEOUT 400 FIXTURES_SETUP mcap_recording)
  conbe_test_needs(record_replay_tests conbe-record conbe-mcap conbe-launch conbe-dxl-sim conbe-hw-dynamixel conbe-eyes
                   conbe-motion conbe-behavior conbe-emotion conbe-cognition conbe-motivation conbe-dopamine conbe-replay
                   datasets)

  # A recorder started after the robot still records its latched topics (SOM maps, parameters).
  add_executable(record_latched_tests record_latched_test.cpp)
  target_link_libraries(record_latched_tests PRIVATE conbe_mcap conbe_runtime conbe_test_support GTest::gtest_main)
  set_target_properties(record_latched_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(record_latched_tests PRIVATE
    CONBE_BIN_DIR="${CMAKE_BINARY_DIR}/bin" CONBE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CONBE_BUILD_DIR="${CMAKE_BINARY_DIR}")
  add_test(NAME RecordLatched.ARecorderStartedAfterTheRobotRecordsItsMapsAndParameters COMMAND record_latched_tests)
  set_tests_properties(RecordLatched.ARecorderStartedAfterTheRobotRecordsItsMapsAndParameters PROPERTIES LABELS replay TIMEOUT 400)
  conbe_test_needs(record_latched_tests conbe-record conbe-mcap conbe-launch conbe-dxl-sim conbe-hw-dynamixel conbe-eyes
                   conbe-motion conbe-behavior conbe-emotion conbe-cognition conbe-motivation conbe-dopamine conbe-replay
                   conbe-bridge conbe-stall-detector datasets)
endif()
