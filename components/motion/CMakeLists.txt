# conbe_motion: arm kinematics and posture (thesis §3.3), behavior primitives (Table 4.2), smoothing.
# Pure library (no DDS, no I/O, no clocks); conbe-motion binds it to topics.
add_library(conbe_motion STATIC
  src/arm_geometry.cpp
  src/classes.cpp
  src/head_geometry.cpp
  src/joint_limits.cpp
  src/kinematics.cpp
  src/motion_config.cpp
  src/motion_controller.cpp
  src/pinhole.cpp
  src/posture.cpp
  src/smoother.cpp
  src/transform.cpp
  src/wrist.cpp)
target_include_directories(conbe_motion PUBLIC include)
target_link_libraries(conbe_motion PUBLIC Eigen3::Eigen)

if(TARGET conbe_runtime AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
  add_executable(conbe-motion src/main.cpp src/motion_params.cpp)
  target_link_libraries(conbe-motion PRIVATE conbe_motion conbe_runtime)
endif()
