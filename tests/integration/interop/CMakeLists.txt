# Interoperability with Cyclone DDS (issue 2): a Cyclone DDS peer, built against Cyclone's C API from
# the conbe IDL, and conbe processes exchange samples both ways on one domain.
# Without Cyclone DDS (cyclonedds-dev + cyclonedds-tools, installed by bringup/install-deps) the
# test is left out with a status message; configuring never fails for it.
find_package(CycloneDDS CONFIG QUIET)
find_program(CYCLONE_IDLC idlc)
if(NOT CycloneDDS_FOUND OR NOT CYCLONE_IDLC)
  message(STATUS "interop: Cyclone DDS (cyclonedds-dev, cyclonedds-tools) not found: interop tests skipped")
  return()
endif()
enable_language(C)

# The IDL the peer needs, with what it includes.
set(idl_names
  builtin_interfaces/msg/Time
  std_msgs/msg/Header
  conbe_msgs/msg/FrameRef
  conbe_msgs/msg/Emotion
  conbe_msgs/msg/JointTargets
  sensor_msgs/msg/JointState)

# Cyclone's idlc names a type after its IDL scope (conbe_msgs::msg::EmotionState), while the conbe
# side registers the ROS 2 name (conbe_msgs::msg::dds_::EmotionState_, fastddsgen -typeros2). So, as
# ROS 2 does for rmw_cyclonedds, the IDL is first rewritten into module dds_ with types named X_
# (ros2_idl.cmake), then idlc compiles the copy. Both steps run at build time.
set(gen_idl ${CMAKE_CURRENT_BINARY_DIR}/cyclone/idl)
set(gen_c ${CMAKE_CURRENT_BINARY_DIR}/cyclone/c)
set(idl_inputs "")
set(gen_sources "")
set(commands "")
foreach(name ${idl_names})
  list(APPEND idl_inputs ${CMAKE_SOURCE_DIR}/idl/${name}.idl)
  list(APPEND gen_sources ${gen_c}/${name}.c)
  list(APPEND commands
    COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_SOURCE_DIR}/idl/${name}.idl -DOUT=${gen_idl}/${name}.idl
            -P ${CMAKE_CURRENT_SOURCE_DIR}/ros2_idl.cmake)
endforeach()
foreach(name ${idl_names})
  list(APPEND commands COMMAND ${CYCLONE_IDLC} -I ${gen_idl} -b ${gen_idl} -o ${gen_c} ${gen_idl}/${name}.idl)
endforeach()
add_custom_command(
  OUTPUT ${gen_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_idl} ${gen_c}
  ${commands}
  DEPENDS ${idl_inputs} ros2_idl.cmake
  COMMENT "idlc: generating Cyclone DDS C types (ROS 2 names) for the interop test"
  VERBATIM)
set_source_files_properties(${gen_sources} PROPERTIES COMPILE_OPTIONS "-w")

add_executable(conbe-interop-cyclone cyclone_peer.c ${gen_sources})
set_target_properties(conbe-interop-cyclone PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
target_include_directories(conbe-interop-cyclone SYSTEM PRIVATE ${gen_c})
target_link_libraries(conbe-interop-cyclone PRIVATE CycloneDDS::ddsc)

# The conbe side of the types the runtime's test talker does not publish.
add_executable(conbe-interop-talker interop_talker_main.cpp)
target_link_libraries(conbe-interop-talker PRIVATE conbe_runtime)

conbe_add_gtest(interop_integration_tests
  SOURCES cyclone_interop_test.cpp
  LIBS conbe_test_support nlohmann_json::nlohmann_json
  LABELS integration)
add_dependencies(interop_integration_tests conbe-interop-cyclone conbe-interop-talker conbe-test-talker conbe-monitor)
