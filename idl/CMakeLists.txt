# All topic types, generated once into one C library (vtol_idl) that every node links,
# plus C++ field tables (vtol_idl_reflection) for tools that print or record any topic.
#
# idlc_generate makes an INTERFACE target whose sources every consumer would compile again;
# linking it PRIVATE into one static library compiles them exactly once.
set(VTOL_IDL_NAMES common plant sensing control allocation detection fault system)
set(VTOL_IDL_FILES "")
set(VTOL_IDL_HEADERS "")
foreach(n ${VTOL_IDL_NAMES})
  list(APPEND VTOL_IDL_FILES ${CMAKE_CURRENT_SOURCE_DIR}/${n}.idl)
  list(APPEND VTOL_IDL_HEADERS ${n}.h)
endforeach()
idlc_generate(TARGET vtol_idl_gen FILES ${VTOL_IDL_FILES} INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}
  DEFAULT_EXTENSIBILITY final)
add_library(vtol_idl STATIC)
target_link_libraries(vtol_idl PRIVATE vtol_idl_gen PUBLIC CycloneDDS::ddsc)
target_include_directories(vtol_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR})

find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(reflection_out ${CMAKE_CURRENT_BINARY_DIR}/vtol_idl_reflection.hpp ${CMAKE_CURRENT_BINARY_DIR}/vtol_idl_reflection.cpp)
add_custom_command(
  OUTPUT ${reflection_out}
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/reflect.py ${CMAKE_CURRENT_BINARY_DIR}
          ${VTOL_IDL_HEADERS} -- ${VTOL_IDL_FILES}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reflect.py ${VTOL_IDL_FILES}
  COMMENT "Generating IDL field tables")
add_library(vtol_idl_reflection STATIC ${CMAKE_CURRENT_BINARY_DIR}/vtol_idl_reflection.cpp)
add_dependencies(vtol_idl_reflection vtol_idl_gen_generate)
target_link_libraries(vtol_idl_reflection PUBLIC vtol_idl)
target_compile_options(vtol_idl_reflection PRIVATE -Wno-invalid-offsetof)
