# The sample apartment is kept as text; the build makes apartment.db from it
# (no binary database is committed). A sample that does not load fails the build.
set(SAMPLE_DB ${CMAKE_CURRENT_BINARY_DIR}/apartment.db)
add_custom_command(
    OUTPUT ${SAMPLE_DB}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${SAMPLE_DB} ${SAMPLE_DB}-wal ${SAMPLE_DB}-shm
    COMMAND sema-cli init ${SAMPLE_DB}
    COMMAND sema-cli load ${SAMPLE_DB} ${CMAKE_CURRENT_SOURCE_DIR}/apartment.txt
    DEPENDS sema-cli ${CMAKE_CURRENT_SOURCE_DIR}/apartment.txt
    COMMENT "Building the sample apartment model"
    VERBATIM)
add_custom_target(sample_db ALL DEPENDS ${SAMPLE_DB})
