# conbe-bench-hw-bus: the bus cycle (1.0: 1 SYNC_WRITE + 9 READs; 2.0: 1 SYNC_WRITE + 1 SYNC_READ) on
# conbe-dxl-sim with wire timing, beside the wire limit and the pty floor.
add_executable(conbe-bench-hw-bus bench_hw_bus.cpp)
target_link_libraries(conbe-bench-hw-bus PRIVATE conbe_hw_dynamixel conbe_test_support conbe_cli)
target_compile_definitions(conbe-bench-hw-bus PRIVATE CONBE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
