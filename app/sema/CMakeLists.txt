add_executable(sema main.cpp)
target_link_libraries(sema PRIVATE sema_ui)
target_compile_definitions(sema PRIVATE SEMA_VERSION="${PROJECT_VERSION}")

# The translations: lupdate reads the GUI's sources and the core's (the Model
# context); `ninja sema_lupdate` refreshes the .ts files, the build compiles
# them to .qm and embeds them under :/i18n (qt_add_translations, Qt 6.4).
file(GLOB sema_tr_sources CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/ui/*.cpp
    ${PROJECT_SOURCE_DIR}/ui/*.h
    ${PROJECT_SOURCE_DIR}/core/model/*.cpp
    ${PROJECT_SOURCE_DIR}/core/model/*.h
    ${PROJECT_SOURCE_DIR}/core/check/*.cpp
    ${PROJECT_SOURCE_DIR}/core/check/*.h
    ${PROJECT_SOURCE_DIR}/core/notation/*.cpp
    ${PROJECT_SOURCE_DIR}/core/notation/*.h
    ${PROJECT_SOURCE_DIR}/core/reason/*.cpp
    ${PROJECT_SOURCE_DIR}/core/monitor/*.cpp
    ${PROJECT_SOURCE_DIR}/core/export/*.cpp
    ${PROJECT_SOURCE_DIR}/app/graphviz/*.cpp
    ${PROJECT_SOURCE_DIR}/app/sema-cli/main.cpp
)
qt_add_translations(sema
    TS_FILES
        ${PROJECT_SOURCE_DIR}/translations/sema_en.ts
        ${PROJECT_SOURCE_DIR}/translations/sema_ru.ts
    SOURCES main.cpp ${sema_tr_sources}
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS -no-obsolete -locations none
)

install(TARGETS sema RUNTIME DESTINATION bin)
install(FILES ${PROJECT_SOURCE_DIR}/resources/sema.desktop DESTINATION share/applications)
install(FILES ${PROJECT_SOURCE_DIR}/resources/sema.svg
        DESTINATION share/icons/hicolor/scalable/apps)
