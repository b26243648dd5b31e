# All topic types, generated once into one C library (vtol_idl) that every node links.
# idlc_generate makes an INTERFACE target whose sources every consumer would compile again;
# linking it PRIVATE into one static library compiles them exactly once.
set(VTOL_IDL_FILES common.idl plant.idl sensing.idl control.idl allocation.idl
    detection.idl fault.idl system.idl)
list(TRANSFORM VTOL_IDL_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
idlc_generate(TARGET vtol_idl_gen FILES ${VTOL_IDL_FILES} INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}
  DEFAULT_EXTENSIBILITY final)
add_library(vtol_idl STATIC)
target_link_libraries(vtol_idl PRIVATE vtol_idl_gen PUBLIC CycloneDDS::ddsc)
target_include_directories(vtol_idl PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
