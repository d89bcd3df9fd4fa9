add_executable(sema-cli main.cpp cli.h cli.cpp plan.cpp simulate.cpp exportpddl.cpp why.cpp transfer.cpp
    server.cpp history.cpp)
target_link_libraries(sema-cli PRIVATE sema_core sema_graphviz)
target_compile_definitions(sema-cli PRIVATE SEMA_VERSION="${PROJECT_VERSION}")

# The check messages in Russian (check --lang ru): the GUI's .ts files, which
# hold the core's contexts too, compiled and embedded under :/i18n.
qt_add_lrelease(sema-cli
    TS_FILES
        ${PROJECT_SOURCE_DIR}/translations/sema_en.ts
        ${PROJECT_SOURCE_DIR}/translations/sema_ru.ts
    QM_FILES_OUTPUT_VARIABLE sema_cli_qm
    NO_GLOBAL_TARGET
)
qt_add_resources(sema-cli sema_cli_i18n PREFIX /i18n BASE ${CMAKE_CURRENT_BINARY_DIR}
    FILES ${sema_cli_qm})
