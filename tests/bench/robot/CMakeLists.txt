add_executable(conbe-bench-robot robot_bench.cpp)
target_link_libraries(conbe-bench-robot PRIVATE conbe_test_support conbe_cli)
target_compile_definitions(conbe-bench-robot PRIVATE
  CONBE_SOURCE_DIR="${CMAKE_SOURCE_DIR}" CONBE_BUILD_DIR="${CMAKE_BINARY_DIR}")
