# ALFA dataset tools: CSV reading, frame assembly and the dataset's evaluation protocol
# and cross-validation (library vtol_alfa, no DDS), and the `vtol-alfa` executable: eval
# and cv (offline, the library only) and replay (publishes a flight on the bus; the DDS part lives in replay.cpp).
vtol_library(vtol_alfa
  SOURCES
    src/topic_csv.cpp
    src/manifest.cpp
    src/frame_assembly.cpp
    src/protocol.cpp
    src/evaluation.cpp
    src/report.cpp
    src/search_space.cpp
    src/cross_validation.cpp
    src/cv_report.cpp
  DEPS vtol_detection_config vtol_common_config)

vtol_executable(vtol-alfa
  SOURCES main.cpp replay.cpp
  DEPS vtol_alfa vtol_detection_node)
