# Datasets (docs/dataset.md): the format (manifest, frame sources, ground truth), its writer, the
# synthetic scenario generator and the conbe-dataset tool.
add_library(conbe_dataset STATIC
  src/dataset_writer.cpp
  src/ffmpeg_video.cpp
  src/frame_source.cpp
  src/generator.cpp
  src/ground_truth.cpp
  src/manifest.cpp
  src/scenario.cpp
  src/scene_renderer.cpp)
target_include_directories(conbe_dataset PUBLIC include)
# Videos are read with FFmpeg itself (ffmpeg_video.hpp says why not through OpenCV's videoio).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale)
target_link_libraries(conbe_dataset PRIVATE PkgConfig::FFMPEG)
# The manifest's errors come from conbe::rt::ConfigNode (file, line, key).
target_link_libraries(conbe_dataset PUBLIC conbe_vision conbe_config ${OpenCV_LIBS} yaml-cpp)

add_executable(conbe-dataset src/dataset_main.cpp)
target_link_libraries(conbe-dataset PRIVATE conbe_dataset conbe_cli)

# The bundled scenarios, generated at build time into build/datasets (never committed).
set(CONBE_DATASETS_DIR ${CMAKE_BINARY_DIR}/datasets CACHE INTERNAL "bundled synthetic datasets")
foreach(condition 1 2)
  set(out ${CONBE_DATASETS_DIR}/condition${condition})
  add_custom_command(
    OUTPUT ${out}/manifest.yaml
    COMMAND $<TARGET_FILE:conbe-dataset> --out ${out} --condition ${condition} --duration 20 --seed ${condition}
    DEPENDS conbe-dataset
    COMMENT "conbe-dataset: bundled scenario condition${condition}"
    VERBATIM)
  list(APPEND dataset_outputs ${out}/manifest.yaml)
endforeach()
add_custom_target(datasets DEPENDS ${dataset_outputs})
