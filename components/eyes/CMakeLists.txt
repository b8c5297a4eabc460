# conbe_eyes: the eye simulator of thesis §3.1.2 (emotion and gaze on the head's two LCDs).
# Pure rendering library (OpenCV core/imgproc); conbe-eyes publishes eyes/image and shows it in windows.
add_library(conbe_eyes STATIC src/eye_renderer.cpp src/eye_style.cpp src/eyes_state.cpp src/gaze.cpp)
target_include_directories(conbe_eyes PUBLIC include)
target_include_directories(conbe_eyes SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(conbe_eyes PUBLIC conbe_vocabulary opencv_core opencv_imgproc)

if(TARGET conbe_runtime AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
  # Windows and snapshot files (highgui, imgcodecs) in a module that conbe-eyes loads only when it
  # needs them (src/eye_gui.hpp): <bin>/../lib/conbe/libconbe_eyes_gui.so.
  add_library(conbe_eyes_gui MODULE src/highgui_eye_gui.cpp)
  target_include_directories(conbe_eyes_gui SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(conbe_eyes_gui PRIVATE opencv_core opencv_highgui opencv_imgcodecs)
  set_target_properties(conbe_eyes_gui PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/conbe)
  add_executable(conbe-eyes src/main.cpp src/eye_gui_module.cpp)
  target_link_libraries(conbe-eyes PRIVATE conbe_eyes conbe_runtime ${CMAKE_DL_LIBS})
  add_dependencies(conbe-eyes conbe_eyes_gui)
endif()
