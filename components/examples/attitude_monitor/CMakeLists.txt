# The example component of docs/ARCHITECTURE.md ("Write a new component"): a core in
# include/, its node and main in node/, on the component host.
add_library(vtol_example_attitude_envelope INTERFACE)
target_include_directories(vtol_example_attitude_envelope INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
vtol_executable(vtol-attitude-monitor SOURCES node/main.cpp DEPS vtol_example_attitude_envelope vtol_common_dds)
