# Benchmark of the expression libraries (never run by ctest; prints its numbers).
add_executable(conbe-bench-expression bench_expression.cpp)
target_link_libraries(conbe-bench-expression PRIVATE conbe_behavior conbe_emotion conbe_cli)
