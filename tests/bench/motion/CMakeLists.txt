# conbe-bench-motion: posture search time per target (81 candidates), the controller's step rate, and
# the rate conbe-motion sustains as a process (never run by ctest; prints its numbers).
if(TARGET conbe-motion)
  add_executable(conbe-bench-motion bench_motion.cpp)
  target_link_libraries(conbe-bench-motion PRIVATE conbe_motion conbe_eyes conbe_runtime conbe_test_support)
  add_dependencies(conbe-bench-motion conbe-motion)
  target_compile_definitions(conbe-bench-motion PRIVATE CONBE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
