# Vision (thesis §4.1.1): the pure library (plus its YAML config through conbe_config, no DDS), the
# message adapter shared by conbe-camera and conbe-replay, and the conbe-vision tool.
add_library(conbe_vision STATIC
  src/annotate.cpp
  src/blob_labeler.cpp
  src/bounded_image.cpp
  src/color_segmenter.cpp
  src/feature_extractor.cpp
  src/features_json.cpp
  src/feeling_distance.cpp
  src/image_codecs.cpp
  src/opencv_threads.cpp
  src/reduced_decode.cpp
  src/vision_config_yaml.cpp)
target_include_directories(conbe_vision PUBLIC include)
target_include_directories(conbe_vision SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(conbe_vision PUBLIC conbe_vocabulary opencv_core opencv_imgproc nlohmann_json::nlohmann_json conbe_config)
# Decoding image files and encoded images (imgcodecs) in a module loaded at the first decode
# (include/conbe/vision/image_codecs.hpp): <bin>/../lib/conbe/libconbe_image_codecs.so.
add_library(conbe_image_codecs MODULE src/opencv_image_codecs.cpp)
target_include_directories(conbe_image_codecs PRIVATE include)
target_include_directories(conbe_image_codecs SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(conbe_image_codecs PRIVATE opencv_core opencv_imgcodecs)
set_target_properties(conbe_image_codecs PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/conbe)
add_dependencies(conbe_vision conbe_image_codecs)

add_executable(conbe-vision src/vision_main.cpp)
target_link_libraries(conbe-vision PRIVATE conbe_vision conbe_cli opencv_imgcodecs)

# Frame -> conbe_msgs::msg::Features, shared by conbe-camera and conbe-replay.
if(TARGET conbe_msgs)
  add_library(conbe_vision_io STATIC
    src/camera_frame_processor.cpp
    src/features_msg.cpp
    src/image_msg.cpp)
  target_link_libraries(conbe_vision_io PUBLIC conbe_vision conbe_msgs)
endif()
