# MCAP (foxglove/mcap's container format, rosbag2's storage): conbe's own writer and reader, pure C++
# without DDS (no MCAP library is packaged in Debian), and conbe-mcap (info, cat).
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

# libFuzzer target for the reader (as hw_dynamixel's): built only when clang++ accepts -fsanitize=fuzzer.
find_program(CONBE_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
set(CONBE_FUZZ_MCAP_READER "")
if(CONBE_CLANGXX)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E echo "extern \"C\" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long){return 0;}"
    OUTPUT_FILE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp)
  execute_process(
    COMMAND ${CONBE_CLANGXX} -fsanitize=fuzzer ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe
    RESULT_VARIABLE fuzz_probe_result OUTPUT_QUIET ERROR_QUIET)
  if(fuzz_probe_result EQUAL 0)
    set(CONBE_FUZZ_MCAP_READER ${CMAKE_BINARY_DIR}/bin/conbe-fuzz-mcap-reader)
    set(fuzz_sources
      ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_mcap_reader.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/src/compression.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/src/crc32.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/src/file_descriptor.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/src/reader.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/src/record_codec.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/src/ros2msg_syntax.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/src/writer.cpp)
    add_custom_command(
      OUTPUT ${CONBE_FUZZ_MCAP_READER}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/bin
      COMMAND ${CONBE_CLANGXX} -std=c++20 -O1 -g -Wall -Wextra -Werror -fsanitize=fuzzer,address,undefined
              -I ${CMAKE_CURRENT_SOURCE_DIR}/include ${fuzz_sources} -lzstd -llz4 -lz -o ${CONBE_FUZZ_MCAP_READER}
      DEPENDS ${fuzz_sources}
      COMMENT "clang++ -fsanitize=fuzzer: conbe-fuzz-mcap-reader"
      VERBATIM)
    add_custom_target(conbe-fuzz-mcap-reader ALL DEPENDS ${CONBE_FUZZ_MCAP_READER})
  endif()
endif()
set(CONBE_FUZZ_MCAP_READER ${CONBE_FUZZ_MCAP_READER} PARENT_SCOPE)

if(TARGET conbe_runtime)
  add_executable(conbe-mcap src/mcap_main.cpp)
  target_link_libraries(conbe-mcap PRIVATE conbe_mcap conbe_runtime nlohmann_json::nlohmann_json CLI11::CLI11)
endif()

if(TARGET conbe_runtime)
  add_executable(conbe-mcap-play src/play_main.cpp)
  target_link_libraries(conbe-mcap-play PRIVATE conbe_mcap conbe_runtime CLI11::CLI11)
endif()
