# Configuration reading, declared parameters and logging alone (no DDS), for pure libraries and tools
# that take YAML.
add_library(conbe_config STATIC src/config.cpp src/log.cpp src/module.cpp src/throttled_log.cpp src/parameters.cpp)
target_include_directories(conbe_config PUBLIC include)
# The log's timestamps and levels: spdlog's pattern formatter (Debian's, built on libfmt).
target_link_libraries(conbe_config PUBLIC yaml-cpp ${CMAKE_DL_LIBS} PRIVATE spdlog::spdlog)

# The command line of every executable (CLI11), with the version and commit of the build.
add_custom_target(conbe_version_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp -P ${CMAKE_SOURCE_DIR}/cmake/version_info.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp
  COMMENT "conbe version and commit")
add_library(conbe_cli STATIC src/command_line.cpp ${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp)
add_dependencies(conbe_cli conbe_version_info)
target_include_directories(conbe_cli PUBLIC include)
target_link_libraries(conbe_cli PUBLIC conbe_config CLI11::CLI11)

# Which shared-memory files live processes map (no DDS): the runtime's ZombiePortGuard and the
# launcher's cleanup.
add_library(conbe_shm STATIC src/shm_mappings.cpp)
target_include_directories(conbe_shm PUBLIC include)

# Declared interfaces (a component's topics, type names, QoS) and the topic graph they make, without
# DDS: the runtime checks a Node against its interface; the launcher, the keystore, replay and
# conbe-report read them.
add_library(conbe_interface STATIC src/interface.cpp src/topic_graph.cpp src/interface_query.cpp src/topic_filter.cpp)
target_include_directories(conbe_interface PUBLIC include)
target_link_libraries(conbe_interface PUBLIC conbe_config PRIVATE conbe_process nlohmann_json::nlohmann_json)

# The component runtime: the only library of conbe that touches DDS entities.
add_library(conbe_runtime STATIC
  src/time.cpp
  src/latency_window.cpp
  src/dds_config.cpp
  src/security.cpp
  src/type_support.cpp
  src/raw_message.cpp
  src/cdr_conversion.cpp
  src/raw_json.cpp
  src/ros2msg.cpp
  src/schema_registry.cpp
  src/dds_entities.cpp
  src/zombie_port_guard.cpp
  src/writer.cpp
  src/reader.cpp
  src/timer_schedule.cpp
  src/executor.cpp
  src/discovery_graph.cpp
  src/pairing_gate.cpp
  src/pairing_watch.cpp
  src/discovery_listener.cpp
  src/ros_discovery_info.cpp
  src/heartbeat.cpp
  src/parameters_message.cpp
  src/node_command_line.cpp
  src/stop_hooks.cpp
  src/stop_signals.cpp
  src/node_impl.cpp
  src/interface_command_line.cpp
  src/held_start.cpp
  src/node.cpp)
target_include_directories(conbe_runtime PUBLIC include)
# OpenSSL (Fast DDS's security plugins use it too): an enclave's certificate dates, checked before
# Fast DDS sees them.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(conbe_runtime PUBLIC conbe_config conbe_interface conbe_cli conbe_shm conbe_msgs yaml-cpp Threads::Threads
                                     PRIVATE nlohmann_json::nlohmann_json OpenSSL::Crypto)
