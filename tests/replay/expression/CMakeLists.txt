# The thesis's Experiment II and Verifications I, II on generated datasets, the whole chain as real
# processes in lockstep (conbe-report), and replay.decode:=reduced against them. They skip when an
# executable of the chain is not built.
# conbe_replay_chain: runs conbe-dataset and conbe-report with a cache (also used by tests/replay/scenarios).
add_library(conbe_replay_chain STATIC chain_run.cpp)
target_include_directories(conbe_replay_chain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(conbe_replay_chain PUBLIC conbe_report conbe_test_support)
target_compile_definitions(conbe_replay_chain PRIVATE
  CONBE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  CONBE_BUILD_DIR="${CMAKE_BINARY_DIR}")
if(TARGET datasets)
  target_compile_definitions(conbe_replay_chain PRIVATE CONBE_BUNDLED_DATASETS="${CONBE_DATASETS_DIR}")
endif()

conbe_add_gtest(expression_replay_tests
  SOURCES experiment_two_test.cpp verification_test.cpp reduced_decode_test.cpp
  LIBS conbe_replay_chain
  LABELS replay)
# Building the tests builds the chain and the bundled datasets they run on.
conbe_test_needs(expression_replay_tests conbe-dataset conbe-replay conbe-dopamine conbe-motivation
                 conbe-cognition conbe-emotion conbe-behavior conbe-report conbe-launch datasets)
