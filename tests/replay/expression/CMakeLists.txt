# The thesis's Experiment II and Verifications I, II on generated datasets, the whole chain as real
# processes in lockstep (conbe-report). They skip when an executable of the chain is not built.
conbe_add_gtest(expression_replay_tests
  SOURCES chain_run.cpp experiment_two_test.cpp verification_test.cpp
  LIBS conbe_report conbe_test_support
  LABELS replay)
