# Topic types: every .idl file here is generated into C++ by fastddsgen at build time (one call for
# all files, since each call pays a JVM start-up) and compiled into the conbe_msgs library.
file(GLOB_RECURSE idl_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)
list(SORT idl_files)
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(gen_sources "")
set(gen_headers "")
foreach(idl ${idl_files})
  get_filename_component(type_name ${idl} NAME_WE)
  list(APPEND gen_sources ${gen_dir}/${type_name}.cxx ${gen_dir}/${type_name}PubSubTypes.cxx)
  list(APPEND gen_headers ${gen_dir}/${type_name}.h ${gen_dir}/${type_name}PubSubTypes.h)
endforeach()

# -typeros2: ROS 2 type names (pkg::msg::dds_::X_). No -typeobject: a Fast DDS reader generated with
# it receives nothing from Cyclone DDS writers (see shared/reference/toolchain.md).
add_custom_command(
  OUTPUT ${gen_sources} ${gen_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
  COMMAND ${FASTDDSGEN} -typeros2 -replace -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${gen_dir} ${idl_files}
  COMMAND ${CMAKE_COMMAND} -DDIR=${gen_dir} -P ${CMAKE_CURRENT_SOURCE_DIR}/flatten_includes.cmake
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
  DEPENDS ${idl_files} flatten_includes.cmake
  COMMENT "fastddsgen: generating C++ for ${CMAKE_CURRENT_SOURCE_DIR}"
  VERBATIM)

# The IDL texts themselves, for the ROS 2 .msg schemas (ros2msg) that tools such as Foxglove decode with.
add_custom_command(
  OUTPUT ${gen_dir}/idl_sources.cpp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} "-DIDL_FILES=${idl_files}"
          -DOUTPUT=${gen_dir}/idl_sources.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_idl.cmake
  DEPENDS ${idl_files} embed_idl.cmake
  COMMENT "embedding the IDL texts"
  VERBATIM)

add_library(conbe_msgs STATIC ${gen_sources} ${gen_dir}/idl_sources.cpp)
target_include_directories(conbe_msgs SYSTEM PUBLIC ${gen_dir})
target_link_libraries(conbe_msgs PUBLIC fastcdr fastrtps)
target_compile_options(conbe_msgs PRIVATE -w)
