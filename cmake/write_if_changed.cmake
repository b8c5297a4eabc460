# conbe_write_if_changed(FILE TEXT): writes TEXT to FILE unless FILE already holds exactly it, so that
# a generated source rewritten at every build recompiles nothing when it did not change.
function(conbe_write_if_changed file text)
  set(old "")
  if(EXISTS ${file})
    file(READ ${file} old)
  endif()
  if(NOT old STREQUAL text)
    file(WRITE ${file} "${text}")
  endif()
endfunction()
