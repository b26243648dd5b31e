# One gtest suite per component, labelled with its name; multi-process tests also carry
# the label `integration`.
add_subdirectory(support)
foreach(suite common vehicle sensing detection identification control allocation scenario sim integration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    if(suite STREQUAL "sim" AND NOT VTOL_BUILD_SIM)
      continue()
    endif()
    add_subdirectory(${suite})
  endif()
endforeach()
