# Detection suite: the streaming core (RLS, ARX, Z-score, angles, bank, config), the node's
# edge (topic conversion, pair subsets), the ALFA tooling (CSV, protocol, evaluation on the
# real flights when ../shared/alfa exists; several folders and the cross-validation on
# synthetic flights always), and the processes over DDS (integration).
vtol_gtest(detection_core_test
  SOURCES rls_test.cpp arx_test.cpp zscore_test.cpp bank_test.cpp effectiveness_test.cpp
  DEPS vtol_detection vtol_detection_config
  LABELS detection)

vtol_gtest(detection_node_edge_test
  SOURCES node_edge_test.cpp
  DEPS vtol_detection_node vtol_detection_config
  LABELS detection)

vtol_gtest(detection_alfa_test
  SOURCES alfa_csv_test.cpp protocol_test.cpp alfa_eval_test.cpp alfa_cv_test.cpp
  DEPS vtol_alfa
  LABELS detection
  TIMEOUT 300)

vtol_gtest(detection_process_test
  SOURCES detector_dds_test.cpp
  DEPS vtol_alfa vtol_detection_node vtol_test_support
  LABELS detection integration
  TIMEOUT 120)
add_dependencies(detection_process_test vtol-detector vtol-alfa)
