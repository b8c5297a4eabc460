# The whole robot (bringup/sim.yaml: replay -> ... -> motion -> hw_dynamixel on conbe-dxl-sim) on the
# bundled datasets; the assertions read the simulator's register dump only (issue 8, item 2).
if(TARGET conbe_motion_params)
  conbe_add_gtest(robot_replay_tests
    SOURCES robot_replay_test.cpp
    LIBS conbe_motion_params conbe_test_support nlohmann_json::nlohmann_json
    LABELS replay)
  # Building the test builds every process of sim.yaml and the datasets it runs on.
  conbe_test_needs(robot_replay_tests conbe-launch conbe-dxl-sim conbe-hw-dynamixel conbe-eyes conbe-motion
                   conbe-behavior conbe-emotion conbe-cognition conbe-motivation conbe-dopamine conbe-replay conbe-stall-detector conbe-bridge
                   conbe-dataset datasets)
endif()

# The whole robot under faults (issue 13): SIGKILL of the launcher leaves no servo with torque on.
if(TARGET conbe_motion_params)
  conbe_add_gtest(robot_fault_tests
    SOURCES robot_faults_test.cpp
    LIBS conbe_test_support nlohmann_json::nlohmann_json
    LABELS replay)
  conbe_test_needs(robot_fault_tests conbe-launch conbe-dxl-sim conbe-hw-dynamixel conbe-eyes conbe-motion
                   conbe-behavior conbe-emotion conbe-cognition conbe-motivation conbe-dopamine conbe-replay conbe-stall-detector conbe-bridge
                   datasets)
endif()
