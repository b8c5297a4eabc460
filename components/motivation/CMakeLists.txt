# Motivation (thesis §4.1.3, eq. 4-19): the pure library and the conbe-motivation process.
add_library(conbe_motivation STATIC src/motivation_model.cpp)
target_include_directories(conbe_motivation PUBLIC include)
target_link_libraries(conbe_motivation PUBLIC conbe_dopamine)

if(TARGET conbe_runtime)
  add_executable(conbe-motivation src/main.cpp)
  target_link_libraries(conbe-motivation PRIVATE conbe_motivation conbe_runtime)
endif()
