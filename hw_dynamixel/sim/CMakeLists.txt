# conbe-dxl-sim: servos on a pty (a test fixture and the embedded default's bus; not a DDS component).
add_library(conbe_dxl_sim STATIC sim_servo.cpp sim_bus.cpp pty.cpp)
target_include_directories(conbe_dxl_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(conbe_dxl_sim PUBLIC conbe_hw_dynamixel nlohmann_json::nlohmann_json)
add_executable(conbe-dxl-sim main.cpp)
target_link_libraries(conbe-dxl-sim PRIVATE conbe_dxl_sim conbe_cli)
