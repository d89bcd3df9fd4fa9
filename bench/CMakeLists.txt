# Benchmarks of the shared core (docs/performance.md). Not part of the test suite:
# nothing here is registered with CTest.

# The large-model generator: QtCore only.
add_executable(sema-gen gen_model.cpp)
target_link_libraries(sema-gen PRIVATE sema_common Qt6::Core)

# Planning benchmarks as models: apartments (chain, grid) and gripper (bench/planner_bench.sh).
add_executable(sema-gen-planning gen_planning.cpp)
target_link_libraries(sema-gen-planning PRIVATE sema_common Qt6::Core)

# The benchmark driver: the core API directly, timed with QElapsedTimer.
add_executable(sema-bench bench_core.cpp bench_stages.cpp bench_stages.h bench_util.h machine.h)
target_link_libraries(sema-bench PRIVATE sema_core)
# To name the commit the numbers are for.
target_compile_definitions(sema-bench PRIVATE SEMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The consistency checker: full and incremental check times.
add_executable(sema-bench-check bench_check.cpp)
target_link_libraries(sema-bench-check PRIVATE sema_core)

# The editor's window on a large model: open, filter, select, edit (offscreen).
if(SEMA_BUILD_GUI)
    add_executable(sema-bench-gui bench_gui.cpp machine.h)
    target_link_libraries(sema-bench-gui PRIVATE sema_ui sema_common)
    target_compile_definitions(sema-bench-gui PRIVATE SEMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# Concurrent clients on one model, and sema-cli's check and plan, on a server or
# in a file (team server, issue 9). Runs itself as the client processes.
add_executable(sema-bench-server bench_server.cpp bench_util.h machine.h stats.h)
target_link_libraries(sema-bench-server PRIVATE sema_core)
target_compile_definitions(sema-bench-server PRIVATE
    SEMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SEMA_CLI="$<TARGET_FILE:sema-cli>"
    SEMA_SAMPLE_DB="${PROJECT_BINARY_DIR}/samples/apartment.db")
add_dependencies(sema-bench-server sema-cli sample_db)
