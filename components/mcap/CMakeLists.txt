# MCAP (foxglove/mcap's container format, rosbag2's storage): conbe's own writer and reader, pure C++
# without DDS (no MCAP library is packaged in Debian), and conbe-mcap (info, check, cat); conbe-replay plays recordings (components/replay).
find_package(PkgConfig REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)

add_library(conbe_mcap STATIC
  src/compression.cpp
  src/crc32.cpp
  src/file_descriptor.cpp
  src/reader.cpp
  src/record_codec.cpp
  src/recover.cpp
  src/ros2msg_syntax.cpp
  src/writer.cpp)
target_include_directories(conbe_mcap PUBLIC include)
target_link_libraries(conbe_mcap PRIVATE ZLIB::ZLIB PkgConfig::ZSTD PkgConfig::LZ4)

# libFuzzer target for the reader (cmake/conbe.cmake: built only when clang++ has libFuzzer).
conbe_add_fuzzer(conbe-fuzz-mcap-reader CONBE_FUZZ_MCAP_READER
  SOURCES fuzz/fuzz_mcap_reader.cpp src/compression.cpp src/crc32.cpp src/file_descriptor.cpp src/reader.cpp
          src/record_codec.cpp src/ros2msg_syntax.cpp src/writer.cpp
  LIBS -lzstd -llz4 -lz)
set(CONBE_FUZZ_MCAP_READER ${CONBE_FUZZ_MCAP_READER} PARENT_SCOPE)

if(TARGET conbe_runtime)
  add_executable(conbe-mcap src/mcap_main.cpp)
  target_link_libraries(conbe-mcap PRIVATE conbe_mcap conbe_record conbe_runtime nlohmann_json::nlohmann_json CLI11::CLI11)
endif()
