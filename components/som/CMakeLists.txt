# conbe_som: a self-organizing map on Eigen (thesis §2.1, §4.2.1). Pure library: no DDS, no I/O
# except the map file.
add_library(conbe_som STATIC
  src/grid.cpp
  src/random.cpp
  src/schedule.cpp
  src/som.cpp
  src/training.cpp
  src/quality.cpp
  src/labels.cpp
  src/map_file.cpp)
target_include_directories(conbe_som PUBLIC include)
target_link_libraries(conbe_som PUBLIC Eigen3::Eigen)
