# Test-only helpers (child processes, domain isolation). Not linked by any product binary.
add_library(vtol_test_support STATIC child_process.cpp)
target_include_directories(vtol_test_support PUBLIC include)
target_compile_definitions(vtol_test_support PRIVATE VTOL_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
vtol_warnings(vtol_test_support)
