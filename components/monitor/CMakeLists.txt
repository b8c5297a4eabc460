add_library(conbe_monitor_lib STATIC src/period_stats.cpp)
target_include_directories(conbe_monitor_lib PUBLIC include)

add_executable(conbe-monitor src/main.cpp)
target_link_libraries(conbe-monitor PRIVATE conbe_monitor_lib conbe_runtime conbe_classes nlohmann_json::nlohmann_json)
