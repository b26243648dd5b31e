# Detection suite: the streaming core (RLS, ARX, Z-score, angles, bank, config) and the
# ALFA tooling (CSV, protocol, evaluation on the real flights when ../shared/alfa exists).
vtol_gtest(detection_core_test
  SOURCES rls_test.cpp arx_test.cpp zscore_test.cpp bank_test.cpp
  DEPS vtol_detection vtol_detection_config
  LABELS detection)

vtol_gtest(detection_alfa_test
  SOURCES alfa_csv_test.cpp protocol_test.cpp alfa_eval_test.cpp
  DEPS vtol_alfa
  LABELS detection
  TIMEOUT 180)
