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

# The editor's flows: edits through the forms, the tree and the text pane, undo, problems.
add_executable(tst_editor tst_editor.cpp)
set_target_properties(tst_editor PROPERTIES AUTOMOC ON)
target_link_libraries(tst_editor PRIVATE sema_ui sema_common Qt6::Test)
target_compile_definitions(tst_editor PRIVATE
    SEMA_PAPER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/paper"
    SEMA_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    SEMA_QM_DIR="$<TARGET_FILE_DIR:sema>")
add_dependencies(tst_editor sema)
add_test(NAME tst_editor COMMAND tst_editor)
set_tests_properties(tst_editor PROPERTIES
    LABELS gui
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8;LANG=C.UTF-8")

# The Problems dock: the checker's diagnostics live, a full check on a worker thread.
add_executable(tst_problems tst_problems.cpp)
set_target_properties(tst_problems PROPERTIES AUTOMOC ON)
target_link_libraries(tst_problems PRIVATE sema_ui sema_common Qt6::Test)
target_compile_definitions(tst_problems PRIVATE
    SEMA_PAPER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/paper"
    SEMA_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

add_test(NAME tst_problems COMMAND tst_problems)
set_tests_properties(tst_problems PROPERTIES
    LABELS gui
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8;LANG=C.UTF-8")

# The Graph dock: classification DOT, Graphviz in-process, the SVG view, export.
add_executable(tst_graph tst_graph.cpp)
set_target_properties(tst_graph PROPERTIES AUTOMOC ON)
target_link_libraries(tst_graph PRIVATE sema_ui sema_common Qt6::Test Qt6::Svg)
target_compile_definitions(tst_graph PRIVATE
    SEMA_PAPER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/paper"
    SEMA_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

add_test(NAME tst_graph COMMAND tst_graph)
set_tests_properties(tst_graph PROPERTIES
    LABELS gui
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8;LANG=C.UTF-8")

# The raw tables inspector: the tables as stored, filtered and sorted in SQL.
add_executable(tst_tableinspector tst_tableinspector.cpp)
set_target_properties(tst_tableinspector PROPERTIES AUTOMOC ON)
target_link_libraries(tst_tableinspector PRIVATE sema_ui sema_common Qt6::Test)
target_compile_definitions(tst_tableinspector PRIVATE
    SEMA_PAPER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/paper"
    SEMA_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

add_test(NAME tst_tableinspector COMMAND tst_tableinspector)
set_tests_properties(tst_tableinspector PROPERTIES
    LABELS gui
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8;LANG=C.UTF-8")

# The rule form: parameters, sections of statements with slot-aware pickers, undo.
add_executable(tst_ruleform tst_ruleform.cpp)
set_target_properties(tst_ruleform PROPERTIES AUTOMOC ON)
target_link_libraries(tst_ruleform PRIVATE sema_ui sema_common Qt6::Test)
target_compile_definitions(tst_ruleform PRIVATE
    SEMA_PAPER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/paper"
    SEMA_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

add_test(NAME tst_ruleform COMMAND tst_ruleform)
set_tests_properties(tst_ruleform PROPERTIES
    LABELS gui
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8;LANG=C.UTF-8")

# The predicate, script and task forms and the fact picker, through their widgets, with undo.
add_executable(tst_forms tst_forms.h tst_forms.cpp tst_forms_script.cpp)
set_target_properties(tst_forms PROPERTIES AUTOMOC ON)
target_link_libraries(tst_forms PRIVATE sema_ui sema_common Qt6::Test)
target_compile_definitions(tst_forms PRIVATE
    SEMA_PAPER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/paper"
    SEMA_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}")

add_test(NAME tst_forms COMMAND tst_forms)
set_tests_properties(tst_forms PROPERTIES
    LABELS gui
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8;LANG=C.UTF-8")
