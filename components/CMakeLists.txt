# Each component: a DDS-free core library, a thin node library, a tiny main.
# Order follows dependencies: common and vehicle first.
foreach(component common vehicle sensing detection identification control allocation scenario examples/attitude_monitor)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
