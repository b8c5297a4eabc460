# hw_dynamixel: the Dynamixel bus (design.md §6). Pure library (codec, parser, servo models, serial
# port, bus transactions, the driver's cycle), the simulator, and the bus component process.
add_library(conbe_hw_dynamixel STATIC
  src/protocol1.cpp
  src/protocol2.cpp
  src/frame_parser.cpp
  src/error_bits.cpp
  src/servo_model.cpp
  src/serial_port.cpp
  src/custom_baud.cpp
  src/bus.cpp
  src/bus_config.cpp
  src/latency_stats.cpp
  src/driver.cpp)
target_include_directories(conbe_hw_dynamixel PUBLIC include)
target_link_libraries(conbe_hw_dynamixel PUBLIC conbe_config yaml-cpp Threads::Threads)

# libFuzzer target for the status parser: needs clang (the project's compiler may be g++), so it is
# built by a custom command only when clang++ accepts -fsanitize=fuzzer.
find_program(CONBE_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
set(CONBE_FUZZ_STATUS_PARSER "")
if(CONBE_CLANGXX)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E echo "extern \"C\" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long){return 0;}"
    OUTPUT_FILE ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp)
  execute_process(
    COMMAND ${CONBE_CLANGXX} -fsanitize=fuzzer ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe.cpp -o ${CMAKE_CURRENT_BINARY_DIR}/fuzz_probe
    RESULT_VARIABLE fuzz_probe_result OUTPUT_QUIET ERROR_QUIET)
  if(fuzz_probe_result EQUAL 0)
    set(CONBE_FUZZ_STATUS_PARSER ${CMAKE_BINARY_DIR}/bin/conbe-fuzz-status-parser)
    set(fuzz_sources
      ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_status_parser.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/src/frame_parser.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/src/protocol1.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/src/protocol2.cpp
      ${CMAKE_CURRENT_SOURCE_DIR}/src/error_bits.cpp)
    add_custom_command(
      OUTPUT ${CONBE_FUZZ_STATUS_PARSER}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/bin
      COMMAND ${CONBE_CLANGXX} -std=c++20 -O1 -g -Wall -Wextra -Werror -fsanitize=fuzzer,address,undefined
              -I ${CMAKE_CURRENT_SOURCE_DIR}/include ${fuzz_sources} -o ${CONBE_FUZZ_STATUS_PARSER}
      DEPENDS ${fuzz_sources}
      COMMENT "clang++ -fsanitize=fuzzer: conbe-fuzz-status-parser"
      VERBATIM)
    add_custom_target(conbe-fuzz-status-parser ALL DEPENDS ${CONBE_FUZZ_STATUS_PARSER})
  endif()
endif()
set(CONBE_FUZZ_STATUS_PARSER ${CONBE_FUZZ_STATUS_PARSER} PARENT_SCOPE)

add_subdirectory(sim)

if(TARGET conbe_runtime AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
  add_executable(conbe-hw-dynamixel src/main.cpp)
  target_link_libraries(conbe-hw-dynamixel PRIVATE conbe_hw_dynamixel conbe_runtime)
endif()
