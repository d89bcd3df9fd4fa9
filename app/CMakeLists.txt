add_subdirectory(sema-cli)
if(SEMA_BUILD_GUI)
    add_subdirectory(sema)
endif()
