# Configuration reading and logging alone (no DDS), for pure libraries and tools that take YAML.
add_library(conbe_config STATIC src/config.cpp src/log.cpp src/throttled_log.cpp)
target_include_directories(conbe_config PUBLIC include)
target_link_libraries(conbe_config PUBLIC yaml-cpp)

# The component runtime: the only library of conbe that touches DDS entities.
add_library(conbe_runtime STATIC
  src/parameters.cpp
  src/time.cpp
  src/dds_config.cpp
  src/type_support.cpp
  src/dds_entities.cpp
  src/node.cpp)
target_include_directories(conbe_runtime PUBLIC include)
target_link_libraries(conbe_runtime PUBLIC conbe_config conbe_msgs yaml-cpp Threads::Threads
                                     PRIVATE nlohmann_json::nlohmann_json)
