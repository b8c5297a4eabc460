# Camera: cv::VideoCapture -> vision library (shared with replay) -> features/<camera>; optional
# monitoring image and recording in the dataset format.
add_executable(conbe-camera src/capture_source.cpp src/main.cpp)
target_link_libraries(conbe-camera PRIVATE conbe_vision_io conbe_dataset conbe_runtime)
