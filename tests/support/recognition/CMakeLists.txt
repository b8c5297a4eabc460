# The recognition chain in one process, shared by the recognition and cognition chain tests.
add_library(conbe_test_recognition STATIC src/recognition_chain.cpp)
target_include_directories(conbe_test_recognition PUBLIC include)
target_link_libraries(conbe_test_recognition PUBLIC conbe_vision conbe_dataset conbe_dopamine conbe_motivation)
