# The stall detector (issue 13): watches the frames on the chain's topics; a run whose frames stop
# reaching the end of the chain fails at once, naming the last stage each frame reached.
add_library(conbe_stall_detector STATIC src/frame_progress.cpp)
target_include_directories(conbe_stall_detector PUBLIC include)
target_compile_features(conbe_stall_detector PUBLIC cxx_std_20)

if(TARGET conbe_runtime)
  add_executable(conbe-stall-detector src/main.cpp)
  target_link_libraries(conbe-stall-detector PRIVATE conbe_stall_detector conbe_runtime)
endif()
