# fastddsgen writes every generated file into one folder but keeps the IDL folders in the includes
# it writes ("std_msgs/msg/Header.h"); point them at the flat file names (unique across packages).
file(GLOB generated ${DIR}/*.h ${DIR}/*.cxx)
foreach(f ${generated})
  file(READ ${f} text)
  string(REGEX REPLACE "#include \"[A-Za-z0-9_]+/msg/([A-Za-z0-9_]+\\.h)\"" "#include \"\\1\"" flat "${text}")
  if(NOT flat STREQUAL text)
    file(WRITE ${f} "${flat}")
  endif()
endforeach()
