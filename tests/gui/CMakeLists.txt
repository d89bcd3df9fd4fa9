# GUI tests: sema_ui over a real model, offscreen (STYLE.md: QT_QPA_PLATFORM as a
# CTest ENVIRONMENT property). Included from tests/CMakeLists.txt when SEMA_BUILD_GUI.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets)

add_executable(tst_mainwindow tst_mainwindow.cpp)
set_target_properties(tst_mainwindow PROPERTIES AUTOMOC ON)
target_link_libraries(tst_mainwindow PRIVATE sema_ui sema_common Qt6::Test)
target_compile_definitions(tst_mainwindow PRIVATE
    SEMA_PAPER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/paper"
    SEMA_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    # The Russian screenshot uses the .qm files the `sema` target compiles.
    SEMA_QM_DIR="$<TARGET_FILE_DIR:sema>")
add_dependencies(tst_mainwindow sema)

add_test(NAME tst_mainwindow COMMAND tst_mainwindow)
set_tests_properties(tst_mainwindow PROPERTIES
    LABELS gui
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8;LANG=C.UTF-8")
