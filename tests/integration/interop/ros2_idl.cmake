# cmake -DIN=file.idl -DOUT=file.idl -P ros2_idl.cmake
# Rewrites one conbe IDL file the way ROS 2 (rosidl_generator_dds_idl, used by rmw_cyclonedds) lays
# types out for DDS: every struct of module pkg::msg moves into an extra module `dds_` and is named
# `X_`, and every reference pkg::msg::X becomes pkg::msg::dds_::X_. The registered type name is then
# pkg::msg::dds_::X_, the name fastddsgen -typeros2 gives the conbe side.
file(READ ${IN} text)
string(REGEX REPLACE "([A-Za-z0-9_]+)::msg::([A-Za-z0-9]+)" "\\1::msg::dds_::\\2_" text "${text}")
string(REGEX REPLACE "struct ([A-Za-z0-9]+)" "struct \\1_" text "${text}")
string(REGEX MATCHALL "module msg {" opens "${text}")
list(LENGTH opens n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "${IN}: expected exactly one 'module msg {', found ${n}")
endif()
string(REPLACE "module msg {" "module msg { module dds_ {" text "${text}")
# Close the extra module: one more "};" before the last one (that of the package module).
string(FIND "${text}" "};" last REVERSE)
string(SUBSTRING "${text}" 0 ${last} head)
string(SUBSTRING "${text}" ${last} -1 tail)
file(WRITE ${OUT} "// Generated from ${IN} by ros2_idl.cmake: do not edit.\n${head}};\n${tail}")
