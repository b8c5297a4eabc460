# Helpers shared by every folder of the project.
include(GoogleTest)

# conbe_add_gtest(NAME SOURCES... LIBS...): a GoogleTest executable whose tests ctest lists one by one.
# Tests that launch processes find the executables in build/bin through CONBE_BIN_DIR.
function(conbe_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    CONBE_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
    CONBE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    CONBE_BUILD_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 300)
endfunction()

# conbe_wanted(NAME OUT): whether folder NAME is part of this configuration (see CONBE_ONLY).
function(conbe_wanted name out)
  if(CONBE_ONLY STREQUAL "" OR name STREQUAL "runtime" OR name STREQUAL "support")
    set(${out} TRUE PARENT_SCOPE)
  else()
    list(FIND CONBE_ONLY ${name} index)
    if(index EQUAL -1)
      set(${out} FALSE PARENT_SCOPE)
    else()
      set(${out} TRUE PARENT_SCOPE)
    endif()
  endif()
endfunction()

# conbe_executables(DIR OUT): every conbe-* executable target defined in DIR and its subdirectories.
function(conbe_executables dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  set(found "")
  foreach(target ${targets})
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE" AND target MATCHES "^conbe-")
      list(APPEND found ${target})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    conbe_executables(${sub} sub_found)
    list(APPEND found ${sub_found})
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

# conbe_test_needs(TEST TARGET...): building TEST builds each TARGET that this configuration has (the
# processes a replay or integration test launches, the datasets it replays); absent ones (CONBE_ONLY)
# are skipped.
function(conbe_test_needs test)
  foreach(target ${ARGN})
    if(TARGET ${target})
      add_dependencies(${test} ${target})
    endif()
  endforeach()
endfunction()

# conbe_add_fuzzer(NAME OUT SOURCES files... [INCLUDES dirs...] [LIBS -lx ...]): a libFuzzer executable bin/NAME built by
# clang++ (the project's compiler may be g++) with -fsanitize=fuzzer,address,undefined, only when
# clang++ accepts -fsanitize=fuzzer. OUT is set to its path in the caller's scope, or to "" when it
# cannot be built (tests then skip it). SOURCES are relative to the caller's folder; its include/ is on
# the include path.
function(conbe_add_fuzzer name out)
  cmake_parse_arguments(FUZZ "" "" "SOURCES;INCLUDES;LIBS" ${ARGN})
  set(${out} "" PARENT_SCOPE)
  find_program(CONBE_CLANGXX NAMES clang++ clang++-16 clang++-15 clang++-14)
  if(NOT CONBE_CLANGXX)
    return()
  endif()
  if(NOT DEFINED CACHE{CONBE_CLANG_HAS_LIBFUZZER})
    set(probe ${CMAKE_BINARY_DIR}/CMakeFiles/fuzz_probe.cpp)
    file(WRITE ${probe} "extern \"C\" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long){return 0;}\n")
    execute_process(COMMAND ${CONBE_CLANGXX} -fsanitize=fuzzer ${probe} -o ${CMAKE_BINARY_DIR}/CMakeFiles/fuzz_probe
                    RESULT_VARIABLE probe_result OUTPUT_QUIET ERROR_QUIET)
    if(probe_result EQUAL 0)
      set(CONBE_CLANG_HAS_LIBFUZZER ON CACHE INTERNAL "clang++ accepts -fsanitize=fuzzer")
    else()
      set(CONBE_CLANG_HAS_LIBFUZZER OFF CACHE INTERNAL "clang++ accepts -fsanitize=fuzzer")
    endif()
  endif()
  if(NOT CONBE_CLANG_HAS_LIBFUZZER)
    return()
  endif()
  set(binary ${CMAKE_BINARY_DIR}/bin/${name})
  list(TRANSFORM FUZZ_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  set(includes -I ${CMAKE_CURRENT_SOURCE_DIR}/include)
  foreach(dir IN LISTS FUZZ_INCLUDES)
    list(APPEND includes -I ${dir})
  endforeach()
  add_custom_command(
    OUTPUT ${binary}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/bin
    COMMAND ${CONBE_CLANGXX} -std=c++20 -O1 -g -Wall -Wextra -Werror -fsanitize=fuzzer,address,undefined
            ${includes} ${FUZZ_SOURCES} ${FUZZ_LIBS} -o ${binary}
    DEPENDS ${FUZZ_SOURCES}
    COMMENT "clang++ -fsanitize=fuzzer: ${name}"
    VERBATIM)
  add_custom_target(${name} ALL DEPENDS ${binary})
  set(${out} ${binary} PARENT_SCOPE)
endfunction()
