# Dopamine (thesis §4.1.2): the pure library (4-1..4-18) and the conbe-dopamine process.
add_library(conbe_dopamine STATIC
  src/ball_shape.cpp
  src/dopamine_model.cpp
  src/dopamine_response.cpp
  src/second_order.cpp
  src/stimulus.cpp)
target_include_directories(conbe_dopamine PUBLIC include)

if(TARGET conbe_runtime)
  add_executable(conbe-dopamine src/main.cpp)
  target_link_libraries(conbe-dopamine PRIVATE conbe_dopamine conbe_runtime)
endif()
