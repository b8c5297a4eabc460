# Replay (stands in for both cameras): dataset -> vision library -> features/{head,hand}.
# Or an MCAP recording (components/mcap, read by RecordingPlayer): its inputs, or every topic.
add_library(conbe_replay STATIC src/dataset_player.cpp src/decode_ahead.cpp src/recording_player.cpp src/replay_mode.cpp src/stream_position.cpp)
target_include_directories(conbe_replay PUBLIC src)
target_link_libraries(conbe_replay PUBLIC conbe_dataset conbe_vision_io conbe_config conbe_interface conbe_mcap conbe_record Threads::Threads)

add_executable(conbe-replay src/main.cpp)
target_link_libraries(conbe-replay PRIVATE conbe_replay conbe_runtime CLI11::CLI11)
