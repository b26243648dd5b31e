# Sensing's DDS shell: the edge conversions, the node on the component host, the main.
# Truth <-> VehicleState/ActuatorState is shared by the plant node (writer) and sensing (reader).
add_library(vtol_plant_truth_messages STATIC truth_messages.cpp)
target_include_directories(vtol_plant_truth_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vtol_plant_truth_messages PUBLIC vtol_plant_truth vtol_idl)
vtol_warnings(vtol_plant_truth_messages)

# SensorData's and ControlSetpoint's codecs, used by every node that reads them.
add_library(vtol_sensing_messages STATIC sensing_messages.cpp)
target_include_directories(vtol_sensing_messages PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vtol_sensing_messages PUBLIC vtol_sensing vtol_idl)
vtol_warnings(vtol_sensing_messages)

add_library(vtol_sensing_node STATIC sensing_node.cpp)
target_link_libraries(vtol_sensing_node PUBLIC vtol_sensing_messages vtol_plant_truth_messages vtol_common_dds)
vtol_warnings(vtol_sensing_node)

vtol_executable(vtol-sensing SOURCES main.cpp DEPS vtol_sensing_node)
