# Unit tests mirror the targets they test; integration suites carry their own labels.
foreach(dir core report transport agent sim supervisor cli integration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
