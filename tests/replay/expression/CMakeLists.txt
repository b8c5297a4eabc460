# The thesis's Experiment II and Verifications I, II on generated datasets, the whole chain as real
# processes in lockstep (conbe-report). They skip when an executable of the chain is not built.
conbe_add_gtest(expression_replay_tests
  SOURCES chain_run.cpp experiment_two_test.cpp verification_test.cpp
  LIBS conbe_report conbe_test_support
  LABELS replay)
# Building the tests builds the chain and the bundled datasets they run on.
foreach(exe conbe-dataset conbe-replay conbe-dopamine conbe-motivation conbe-cognition conbe-emotion conbe-behavior conbe-report)
  if(TARGET ${exe})
    add_dependencies(expression_replay_tests ${exe})
  endif()
endforeach()
if(TARGET datasets)
  add_dependencies(expression_replay_tests datasets)
  target_compile_definitions(expression_replay_tests PRIVATE CONBE_BUNDLED_DATASETS="${CONBE_DATASETS_DIR}")
endif()
