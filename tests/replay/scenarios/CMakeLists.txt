# Issue 12: the thesis's behaviour on scenes the bundled conditions do not have (camera noise and blur,
# lighting, two objects, a person, an occluded or smaller ball, a slow approach), each a seeded
# conbe-dataset scenario replayed through the whole chain in lockstep (conbe-report) and asserted per
# ground-truth phase. docs/fidelity.md lists them.
if(TARGET conbe_replay_chain)
  conbe_add_gtest(scenario_replay_tests
    SOURCES scenario_replay_test.cpp
    LIBS conbe_replay_chain
    LABELS replay)
  conbe_test_needs(scenario_replay_tests conbe-dataset conbe-replay conbe-dopamine conbe-motivation
                   conbe-cognition conbe-emotion conbe-behavior conbe-report)
endif()
