# One test executable per component; core tests link only sema_core (DESIGN §1).
function(sema_core_test name)
    add_executable(${name} core/${name}.cpp core/testutil.h core/testutil.cpp)
    target_link_libraries(${name} PRIVATE sema_core Qt6::Test SQLite::SQLite3)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core)
    target_compile_definitions(${name} PRIVATE
        SEMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SEMA_CLI="$<TARGET_FILE:sema-cli>"
        SEMA_SAMPLE_DB="${PROJECT_BINARY_DIR}/samples/apartment.db")
    add_test(NAME ${name} COMMAND ${name})
endfunction()

sema_core_test(tst_store)
sema_core_test(tst_model)
sema_core_test(tst_history)
add_dependencies(tst_history sema-cli)
sema_core_test(tst_closure)
sema_core_test(tst_notation)
sema_core_test(tst_apply)
sema_core_test(tst_cli)
sema_core_test(tst_check)
add_dependencies(tst_cli sema-cli)
add_dependencies(tst_notation sample_db)
add_dependencies(tst_check sample_db)
sema_core_test(tst_checkcases)
add_dependencies(tst_checkcases sema-cli)
sema_core_test(tst_planner)
add_dependencies(tst_planner sema-cli sample_db)
sema_core_test(tst_planner_brute)
target_sources(tst_planner_brute PRIVATE core/brute_solver.h core/brute_solver.cpp
    core/brute_generator.h core/brute_generator.cpp)
sema_core_test(tst_pddl)
target_sources(tst_pddl PRIVATE core/pddlreader.h core/pddlreader.cpp)
add_dependencies(tst_pddl sema-cli sample_db)
sema_core_test(tst_monitor)
add_dependencies(tst_monitor sema-cli sample_db)
sema_core_test(tst_monitor_cli)
add_dependencies(tst_monitor_cli sema-cli sample_db)
sema_core_test(tst_whynot)
add_dependencies(tst_whynot sema-cli sample_db)
# Hostile and broken model files: read without harm, refused with one message.
sema_core_test(tst_hostile)
add_dependencies(tst_hostile sema-cli sample_db)
# Names that are SQL, quotes, markup: stored, printed, loaded and exported exactly.
sema_core_test(tst_injection)
add_dependencies(tst_injection sema-cli)
# A classification 2,000 deep, 100,000 children, 20-parameter rules, a file one may not write.
sema_core_test(tst_extremes)
add_dependencies(tst_extremes sema-cli sample_db)
# Two programs on one file; SIGKILL in the middle of a load and of a bulk edit.
sema_core_test(tst_concurrency)
add_dependencies(tst_concurrency sema-cli)
# push and pull between a file and the server (runs as tst_transfer@postgresql only).
sema_core_test(tst_transfer)
add_dependencies(tst_transfer sema-cli sample_db)
# The reader and editor roles of sema-cli server-init, and passwords (tst_roles@postgresql only).
sema_core_test(tst_roles)
add_dependencies(tst_roles sema-cli sample_db)

# The same suites again on a PostgreSQL server (issue 9): a throwaway cluster
# started for the run (scripts/pg-cluster), every model the suites make in a
# schema of its own there (testutil.h, onServer()).
file(GLOB SEMA_PG_INITDB /usr/lib/postgresql/*/bin/initdb)
if(SEMA_PG_INITDB)
    # In /tmp, not in the build folder: as root the server runs as the postgres
    # user, who may not enter a root-owned checkout; a short path also keeps the
    # socket's name within the 107 bytes a Unix socket may have.
    string(MD5 SEMA_PG_TAG "${PROJECT_BINARY_DIR}")
    string(SUBSTRING "${SEMA_PG_TAG}" 0 10 SEMA_PG_TAG)
    set(SEMA_PG_DIR /tmp/sema-pg-${SEMA_PG_TAG})
    set(SEMA_PG_SERVER "postgresql://sema@/sema?host=${SEMA_PG_DIR}&port=54329")
    add_test(NAME postgresql_start
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/pg-cluster start ${SEMA_PG_DIR})
    add_test(NAME postgresql_stop
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/pg-cluster stop ${SEMA_PG_DIR})
    set_tests_properties(postgresql_start PROPERTIES FIXTURES_SETUP postgresql LABELS postgresql)
    set_tests_properties(postgresql_stop PROPERTIES FIXTURES_CLEANUP postgresql LABELS postgresql)
    foreach(name tst_model tst_closure tst_notation tst_apply tst_check tst_planner tst_monitor
                 tst_injection tst_transfer tst_store tst_history tst_roles)
        add_test(NAME ${name}@postgresql COMMAND ${name})
        set_tests_properties(${name}@postgresql PROPERTIES
            FIXTURES_REQUIRED postgresql
            ENVIRONMENT "SEMA_TEST_SERVER=${SEMA_PG_SERVER}"
            LABELS postgresql)
    endforeach()
else()
    message(STATUS "PostgreSQL server not installed: the @postgresql test runs are left out "
                   "(scripts/deps installs it)")
endif()

if(SEMA_BUILD_GUI)
    add_subdirectory(gui)
endif()
