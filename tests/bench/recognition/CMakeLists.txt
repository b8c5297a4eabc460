# Recognition benchmarks: printed numbers, never run by ctest.
add_executable(conbe-bench-vision bench_vision.cpp)
target_link_libraries(conbe-bench-vision PRIVATE conbe_vision conbe_dataset conbe_cli)

add_executable(conbe-bench-replay bench_replay.cpp)
target_link_libraries(conbe-bench-replay PRIVATE conbe_dataset conbe_test_support conbe_cli)
add_dependencies(conbe-bench-replay conbe-replay conbe-dopamine conbe-motivation)
