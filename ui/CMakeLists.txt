# The editor's widgets and item models, a library over the core (DESIGN §1):
# the `sema` executable is a thin main.cpp over it, and the GUI tests link it.
add_library(sema_ui STATIC
    elementref.h
    document.h
    document.cpp
    icons.h
    icons.cpp
    termtreemodel.h
    termtreemodel.cpp
    grouppropsmodel.h
    grouppropsmodel.cpp
    elementtext.h
    elementtext.cpp
    navigatorpage.h
    navigatorpage.cpp
    navigator.h
    navigator.cpp
    summaryview.h
    summaryview.cpp
    termpicker.h
    termpicker.cpp
    notationhighlighter.h
    notationhighlighter.cpp
    notationpane.h
    notationpane.cpp
    fieldundo.h
    fieldundo.cpp
    elementform.h
    elementform.cpp
    termform.h
    termform.cpp
    groupform.h
    groupform.cpp
    formutil.h
    formutil.cpp
    rangespinbox.h
    rangespinbox.cpp
    namechooser.h
    namechooser.cpp
    factpicker.h
    factpicker.cpp
    factlist.h
    factlist.cpp
    predicateform.h
    predicateform.cpp
    scriptstepwidget.h
    scriptstepwidget.cpp
    scriptform.h
    scriptform.cpp
    taskform.h
    taskform.cpp
    statementlist.h
    statementlist.cpp
    statementlist_args.cpp
    ruleform.h
    ruleform.cpp
    ruleform_params.cpp
    elementeditor.h
    elementeditor.cpp
    settingsdialog.h
    settingsdialog.cpp
    svggraphview.h
    svggraphview.cpp
    classgraph.h
    classgraph.cpp
    problemsmodel.h
    problemsmodel.cpp
    workerthreads.h
    workerthreads.cpp
    problemsdock.h
    problemsdock.cpp
    tasksdock.h
    tasksdock.cpp
    changehistory.h
    changehistory.cpp
    tableinspector.h
    tableinspector.cpp
    simulationdata.h
    simulationdata.cpp
    simulationmodels.h
    simulationmodels.cpp
    simtimeline.h
    simtimeline.cpp
    montecarlochart.h
    montecarlochart.cpp
    simulationview.h
    simulationview.cpp
    simulationview_workers.cpp
    planjob.h
    planjob.cpp
    plansetup.h
    plansetup.cpp
    stateexplorer.h
    stateexplorer.cpp
    whynotview.h
    whynotview.cpp
    plandebugger.h
    plandebugger.cpp
    mainwindow.h
    mainwindow.cpp
    mainwindow_elements.cpp
    mainwindow_files.cpp
)
target_include_directories(sema_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Qt6::Svg: the icons are SVG, drawn by the SVG icon engine plugin that Qt6::Svg backs.
target_link_libraries(sema_ui PUBLIC sema_core sema_common Qt6::Widgets PRIVATE Qt6::Svg)
# The graph docks lay out DOT with libgvc (sema_graphviz); Qt6::SvgWidgets shows
# the SVG (QGraphicsSvgItem).
target_link_libraries(sema_ui PUBLIC sema_graphviz PRIVATE Qt6::SvgWidgets)

set(sema_icons
    sema.svg
    icons/term-type.svg
    icons/term-constant.svg
    icons/predicate.svg
    icons/group.svg
    icons/rule.svg
    icons/rule-logic.svg
    icons/rule-action.svg
    icons/rule-event.svg
    icons/script.svg
    icons/task.svg
)
list(TRANSFORM sema_icons PREPEND ${PROJECT_SOURCE_DIR}/resources/)
qt_add_resources(sema_ui sema_icons
    PREFIX /
    BASE ${PROJECT_SOURCE_DIR}/resources
    FILES ${sema_icons}
)
