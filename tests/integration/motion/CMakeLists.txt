if(TARGET conbe-motion)
  conbe_add_gtest(motion_integration_test
    SOURCES motion_process_test.cpp
    LIBS conbe_motion_params conbe_test_support
    LABELS integration)
  add_dependencies(motion_integration_test conbe-motion)
endif()
if(TARGET conbe-eyes)
  conbe_add_gtest(eyes_integration_test
    SOURCES eyes_window_test.cpp
    LIBS conbe_runtime conbe_test_support
    LABELS integration)
  add_dependencies(eyes_integration_test conbe-eyes)
endif()
