# conbe-bench-soak (issue 13, item 9): the whole robot on a looped dataset for a given time. CI runs
# it for 100 s with --check (no reliable sample lost, no restart, no stall); the hour is for the record.
add_executable(conbe-bench-soak soak_bench.cpp)
target_link_libraries(conbe-bench-soak PRIVATE conbe_test_support conbe_cli)
target_compile_definitions(conbe-bench-soak PRIVATE
  CONBE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CONBE_BUILD_DIR="${CMAKE_BINARY_DIR}")
if(TARGET conbe_motion_params)
  add_test(NAME Soak.TwoMinutesOfTheWholeRobotLoseNoReliableSampleAndRestartNothing
           COMMAND conbe-bench-soak --duration-s 100 --check)
  set_tests_properties(Soak.TwoMinutesOfTheWholeRobotLoseNoReliableSampleAndRestartNothing PROPERTIES
                       LABELS replay TIMEOUT 400)
  conbe_test_needs(conbe-bench-soak conbe-launch conbe-dxl-sim conbe-hw-dynamixel conbe-eyes conbe-motion
                   conbe-behavior conbe-emotion conbe-cognition conbe-motivation conbe-dopamine conbe-replay
                   conbe-stall-detector datasets)
endif()
