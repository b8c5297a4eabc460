# conbe-record: every topic to MCAP (components/mcap) through the topics-as-bytes API; the pure
# part (filter, stamps, the queue and writer thread, metadata) is a library tested without DDS.
if(TARGET conbe_mcap)
  add_library(conbe_record STATIC src/frame_stamp.cpp src/recording.cpp src/run_metadata.cpp)
  target_include_directories(conbe_record PUBLIC include)
  target_link_libraries(conbe_record PUBLIC conbe_mcap PRIVATE yaml-cpp Threads::Threads)

  if(TARGET conbe_runtime)
    add_executable(conbe-record src/main.cpp)
    target_link_libraries(conbe-record PRIVATE conbe_record conbe_runtime CLI11::CLI11)
  endif()
endif()
