add_executable(sema-cli main.cpp)
target_link_libraries(sema-cli PRIVATE sema_core)
target_compile_definitions(sema-cli PRIVATE SEMA_VERSION="${PROJECT_VERSION}")
