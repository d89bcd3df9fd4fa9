add_executable(sema-cli main.cpp)
target_link_libraries(sema-cli PRIVATE sema_core)
