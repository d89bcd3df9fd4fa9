# GUI tests: sema_ui over a real model, offscreen (STYLE.md: QT_QPA_PLATFORM as a
# CTest ENVIRONMENT property). Included from tests/CMakeLists.txt when SEMA_BUILD_GUI.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets Svg)

# sema_gui_test(NAME SOURCES … [LIBS …] [TRANSLATIONS]): TRANSLATIONS for a test that
# takes Russian screenshots with the .qm files the `sema` target compiles.
function(sema_gui_test name)
    cmake_parse_arguments(ARG "TRANSLATIONS" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    target_link_libraries(${name} PRIVATE sema_ui sema_common Qt6::Test ${ARG_LIBS})
    target_compile_definitions(${name} PRIVATE
        SEMA_PAPER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../data/paper"
        SEMA_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
        SEMA_SAMPLE_DB="${PROJECT_BINARY_DIR}/samples/apartment.db")
    add_dependencies(${name} sample_db)
    if(ARG_TRANSLATIONS)
        target_compile_definitions(${name} PRIVATE SEMA_QM_DIR="$<TARGET_FILE_DIR:sema>")
        add_dependencies(${name} sema)
    endif()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES
        LABELS gui
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8;LANG=C.UTF-8")
endfunction()

# The window: the navigator's trees, the filter, files, settings, screenshots.
sema_gui_test(tst_mainwindow SOURCES tst_mainwindow.h tst_mainwindow.cpp tst_mainwindow_files.cpp
    tst_mainwindow_shared.cpp TRANSLATIONS)
# Another program writing the same model: sema-cli, to load into it.
target_compile_definitions(tst_mainwindow PRIVATE SEMA_CLI="$<TARGET_FILE:sema-cli>")
add_dependencies(tst_mainwindow sema-cli)
if(SEMA_PG_SERVER)
    # The shared-model tests again with the model on the test cluster: windows
    # and sema-cli as clients of one server model, live by PostgreSQL's NOTIFY.
    add_test(NAME tst_mainwindow@postgresql
             COMMAND tst_mainwindow anotherProgramsEditIsShown
                     anotherProgramsEditKeepsTypedNotation undoOfAnotherProgramsChangeIsRefused
                     twoWindowsAndTheCliShareOneModel renameOnStaleDataIsRefused
                     notationApplyOnStaleDataIsRefused waitForAnotherWriterIsShown
                     changeHistoryShowsWhoAndReverts)
    set_tests_properties(tst_mainwindow@postgresql PROPERTIES
        FIXTURES_REQUIRED postgresql
        LABELS "gui;postgresql"
        ENVIRONMENT
            "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8;LANG=C.UTF-8;SEMA_TEST_SERVER=${SEMA_PG_SERVER}")
endif()
# A server model the user may only read, and the password dialog (tst_roles_window@postgresql only).
sema_gui_test(tst_roles_window SOURCES tst_roles_window.cpp)
if(SEMA_PG_SERVER)
    add_test(NAME tst_roles_window@postgresql COMMAND tst_roles_window)
    set_tests_properties(tst_roles_window@postgresql PROPERTIES
        FIXTURES_REQUIRED postgresql
        LABELS "gui;postgresql"
        ENVIRONMENT
            "QT_QPA_PLATFORM=offscreen;LC_ALL=C.UTF-8;LANG=C.UTF-8;SEMA_TEST_SERVER=${SEMA_PG_SERVER}")
endif()
# The editor's flows: edits through the forms, the tree and the text pane, undo, problems.
sema_gui_test(tst_editor SOURCES tst_editor.h tst_editor.cpp tst_editor_text.cpp tst_editor_docks.cpp
    TRANSLATIONS)
# The Problems dock: the checker's diagnostics live, a full check on a worker thread.
sema_gui_test(tst_problems SOURCES tst_problems.cpp)
# The Graph dock: classification DOT, Graphviz in-process, the SVG view, export.
sema_gui_test(tst_graph SOURCES tst_graph.cpp LIBS Qt6::Svg)
# The raw tables inspector: the tables as stored, filtered and sorted in SQL.
sema_gui_test(tst_tableinspector SOURCES tst_tableinspector.cpp)
# The rule form: parameters, sections of statements with slot-aware pickers, undo, and the
# form in the main window at a user's sizes in Russian.
sema_gui_test(tst_ruleform SOURCES tst_ruleform.h tst_ruleform.cpp tst_ruleform_params.cpp
    tst_ruleform_statements.cpp tst_ruleform_window.cpp TRANSLATIONS)
# The predicate, script, task and group forms and the fact picker, through their widgets, with undo.
sema_gui_test(tst_forms SOURCES tst_forms.h tst_forms.cpp tst_forms_script.cpp tst_forms_group.cpp)
# What an edit makes the views read again, on the sample apartment.
sema_gui_test(tst_refresh SOURCES tst_refresh.cpp)
# The Tasks dock: the model's Tasks re-run on a worker thread after every edit, and
# the dock in the main window, with screenshots in English and Russian.
sema_gui_test(tst_tasksdock SOURCES tst_tasksdock.cpp TRANSLATIONS)
# The plan debugger's Simulation view: a run stepped through, the state panel, the timeline,
# Monte Carlo on a worker thread, the export, and screenshots in both languages.
sema_gui_test(tst_simulation SOURCES tst_simulation.cpp TRANSLATIONS)
# The plan debugger: plan a sample task, the plan's graph and the planning graph, the state
# explorer, saving the plan as a Script and undoing it, screenshots in both languages.
sema_gui_test(tst_plandebugger SOURCES tst_plandebugger.cpp TRANSLATIONS)
