# MCAP writing and reading speed (issue 15's benchmark; reported, not asserted).
if(TARGET conbe_record)
  add_executable(conbe-bench-mcap bench_mcap.cpp)
  target_link_libraries(conbe-bench-mcap PRIVATE conbe_record conbe_mcap conbe_cli)
endif()
