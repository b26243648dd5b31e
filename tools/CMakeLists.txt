# Command-line tools built from C++ (scripts in this folder need no build).
foreach(tool topic alfa bench supervision)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${tool}/CMakeLists.txt)
    add_subdirectory(${tool})
  endif()
endforeach()
