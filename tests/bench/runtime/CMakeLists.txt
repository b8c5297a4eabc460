add_executable(conbe-bench-pingpong pingpong_bench.cpp)
target_link_libraries(conbe-bench-pingpong PRIVATE conbe_runtime)
