if(TARGET conbe-replay)
  conbe_add_gtest(replay_recording_integration_test
    SOURCES recording_replay_test.cpp
    LIBS conbe_mcap conbe_runtime conbe_test_support
    LABELS integration)
  target_include_directories(replay_recording_integration_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/integration/motion)
  add_dependencies(replay_recording_integration_test conbe-replay conbe-test-mute-participant conbe-stall-detector)
endif()
