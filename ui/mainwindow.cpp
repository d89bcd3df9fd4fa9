#include "mainwindow.h"

#include "changehistory.h"
#include "classgraph.h"
#include "document.h"
#include "elementeditor.h"
#include "fieldundo.h"
#include "icons.h"
#include "navigator.h"
#include "plandebugger.h"
#include "problemsdock.h"
#include "settingsdialog.h"
#include "store/database.h"
#include "summaryview.h"
#include "tableinspector.h"
#include "tasksdock.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFrame>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStackedWidget>
#include <QStandardItemModel>
#include <QStatusBar>
#include <QStyle>
#include <QThread>
#include <QTimer>
#include <QToolBar>
#include <QUndoGroup>
#include <QUndoView>
#include <QVBoxLayout>

namespace sema::ui {

namespace {

const QString GeometryKey = QStringLiteral("mainWindow/geometry");
const QString StateKey = QStringLiteral("mainWindow/state");
const QString EnglishNotationKey = QStringLiteral("notation/english");

// Version 2: the editor's docks (Problems, Graph, Tables, Undo History);
// 3: the Tasks dock, tabified with Problems, which an older layout does not place;
// 4: the Change History dock, tabified with Problems.
constexpr int StateVersion = 4;

} // namespace

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent)
    , m_navigator(new Navigator(this))
    , m_centralArea(new QWidget(this))
    , m_banner(new QFrame(m_centralArea))
    , m_bannerText(new QLabel(m_banner))
    , m_bannerButton(new QPushButton(m_banner))
    , m_central(new QStackedWidget(m_centralArea))
    , m_summary(new SummaryView(m_central))
    , m_editor(new ElementEditor(m_central))
    , m_problems(new ProblemsWidget(this))
    , m_tasks(new TasksWidget(this))
    , m_graph(new ClassGraphWidget(this))
    , m_tables(new TableInspector(this))
    , m_undoGroup(new QUndoGroup(this))
    , m_undoView(new QUndoView(m_undoGroup, this))
    , m_changeHistory(new ChangeHistoryWidget(this))
    , m_fieldUndo(new FieldUndo(this))
    , m_readOnlyLabel(new QLabel(this))
    , m_problemCounts(new QLabel(this))
    , m_taskCounts(new QLabel(this))
    , m_planDebugger(new PlanDebugger(this))
{
    // Its own window, over this one; it closes with it.
    m_planDebugger->setWindowFlag(Qt::Window);
    setObjectName(QStringLiteral("mainWindow"));
    setWindowIcon(Icons::app());
    setAcceptDrops(true);

    // The banner over the editor says why a model cannot be edited, and how to fix it.
    m_banner->setObjectName(QStringLiteral("readOnlyBanner"));
    m_banner->setStyleSheet(
        QStringLiteral("#readOnlyBanner { background: #fff4d6; border-bottom: 1px solid #e6c26e; }"
                       "#readOnlyBanner QLabel { color: #5c4300; }"));
    auto *bannerLayout = new QHBoxLayout(m_banner);
    bannerLayout->setContentsMargins(12, 6, 12, 6);
    m_bannerText->setWordWrap(true);
    bannerLayout->addWidget(m_bannerText, 1);
    bannerLayout->addWidget(m_bannerButton);
    m_bannerButton->setText(tr("Save as Sema Model…"));
    m_banner->hide();

    m_central->addWidget(m_summary);
    m_central->addWidget(m_editor);
    auto *centralLayout = new QVBoxLayout(m_centralArea);
    centralLayout->setContentsMargins(0, 0, 0, 0);
    centralLayout->setSpacing(0);
    centralLayout->addWidget(m_banner);
    centralLayout->addWidget(m_central, 1);
    setCentralWidget(m_centralArea);

    m_undoView->setEmptyLabel(tr("<opened>"));
    m_undoView->setObjectName(QStringLiteral("undoView"));

    m_readOnlyLabel->setText(tr("Read-only"));
    m_readOnlyLabel->setContentsMargins(6, 0, 6, 0);
    m_readOnlyLabel->hide();
    m_problemCounts->setContentsMargins(6, 0, 6, 0);
    statusBar()->addPermanentWidget(m_problemCounts);
    m_taskCounts->setContentsMargins(6, 0, 6, 0);
    statusBar()->addPermanentWidget(m_taskCounts);
    statusBar()->addPermanentWidget(m_readOnlyLabel);

    createActions();
    createDocks();
    createMenus();
    // Undo and redo work from the debugger's window too (a saved plan is an edit).
    m_planDebugger->addActions({m_undoAction, m_redoAction});

    connect(m_navigator, &Navigator::elementSelected, this, &MainWindow::showElement);
    connect(m_navigator, &Navigator::superclassDropped, this, &MainWindow::onSuperclassDropped);
    connect(m_summary, &SummaryView::openRequested, this, &MainWindow::showOpenDialog);
    connect(m_editor, &ElementEditor::openElement, this, &MainWindow::openElement);
    connect(m_graph, &ClassGraphWidget::termActivated, this, [this](Id term) {
        openElement({ElementKind::Term, term});
    });
    connect(m_problems, &ProblemsWidget::problemActivated, this, &MainWindow::openProblem);
    connect(m_planDebugger, &PlanDebugger::openRequested, this,
            [this](const check::ElementRef &element) {
                openProblem(element, {});
                raise();
                activateWindow();
            });
    connect(m_problems, &ProblemsWidget::countsChanged, this, [this](int errors, int warnings) {
        m_problemCounts->setText(tr("%n error(s)", nullptr, errors) + QStringLiteral(", ") +
                                 tr("%n warning(s)", nullptr, warnings));
    });
    // For now the task's form; a failing task will open in the plan panel.
    // A task opens in the editor; a failing one also in the plan debugger, planned.
    connect(m_tasks, &TasksWidget::taskActivated, this, [this](Id task) {
        openElement({ElementKind::Task, task});
        const QModelIndex index = m_tasks->model()->index(m_tasks->rowOf(task), 0);
        if (index.data(TasksWidget::StateRole).toInt() == int(TasksWidget::State::Failed))
            showPlanDebugger(task);
    });
    connect(m_changeHistory, &ChangeHistoryWidget::revertRequested, this,
            &MainWindow::revertChange);
    connect(m_tasks, &TasksWidget::countsChanged, this, [this](int, int failed) {
        m_taskCounts->setText(failed ? tr("%n task(s) failing", nullptr, failed) : QString());
    });
    connect(m_bannerButton, &QPushButton::clicked, this, &MainWindow::showSaveAsSemaDialog);
    connect(m_undoGroup, &QUndoGroup::cleanChanged, this, [this] { updateTitle(); });
    // Another program writing the same file (sema-cli, a second editor): noticed
    // within a second, by SQLite's data_version, which only another connection's
    // commit changes. PRAGMA data_version reads no page: cheap enough to ask often.
    installDatabaseHooks();
    m_externalCheck = new QTimer(this);
    m_externalCheck->setInterval(ExternalCheckMs);
    connect(m_externalCheck, &QTimer::timeout, this, &MainWindow::lookForExternalChanges);
    connect(m_problems, &ProblemsWidget::fullCheckFinished, this, [this](bool ok) {
        // A cancelled or failed check is not started again by itself.
        if (std::exchange(m_recheckWhenDone, false) && ok && m_document)
            m_problems->startFullCheck(m_document->path());
    });

    readSettings();
    updateTitle();
    updateActions();
    statusBar()->showMessage(tr("Open a model with File ▸ Open… or drop a .db file here."));
}

void MainWindow::lookForExternalChanges()
{
    // Not under a dialog or a menu: the views must not change beneath code that
    // is waiting for the user; the next tick after it closes looks.
    if (m_document && !m_document->database().inTransaction() &&
        !QApplication::activeModalWidget() && !QApplication::activePopupWidget())
        m_document->checkExternalChanges();
}

MainWindow::~MainWindow()
{
    // The views refer to the document: detach them before it goes.
    setDocument(nullptr);
}

void MainWindow::installDatabaseHooks()
{
    // Once for the application, whichever window comes and goes: they are the
    // core's, not one window's.
    static bool installed = false;
    if (std::exchange(installed, true))
        return;
    // An edit that has to wait for another program's write blocks this thread for
    // up to Database::BusyTimeoutMs: the window of that model says so before it does.
    Database::setWaitNotice([](const QString &path) {
        if (QThread::currentThread() != qApp->thread())
            return;
        for (QWidget *top : QApplication::topLevelWidgets()) {
            auto *window = qobject_cast<MainWindow *>(top);
            if (!window || !window->document() || window->document()->path() != path)
                continue;
            window->statusBar()->showMessage(
                tr("Waiting: %1 is being written by another program…").arg(path), StatusMessageMs);
            window->statusBar()->repaint();
        }
    });
    // Only the GUI thread asks: the views' worker threads reconnect with the
    // password given here, which Database keeps in memory for the session.
    Database::setPasswordPrompt([](const QString &connection,
                                   bool again) -> std::optional<QString> {
        if (QThread::currentThread() != qApp->thread())
            return std::nullopt;
        bool ok = false;
        const QString password =
            QInputDialog::getText(QApplication::activeWindow(), tr("Password"),
                                  (again ? tr("The server refused the password. Password for %1:")
                                         : tr("The server asks for a password. Password for %1:"))
                                      .arg(connection),
                                  QLineEdit::Password, QString(), &ok);
        return ok ? std::optional<QString>(password) : std::nullopt;
    });
}

// ---------------------------------------------------------------- actions

void MainWindow::createActions()
{
    createFileActions();
    createEditActions();

    m_englishNotationAction = new QAction(tr("&English Notation Keywords"), this);
    m_englishNotationAction->setObjectName(QStringLiteral("englishNotationAction"));
    m_englishNotationAction->setCheckable(true);
    m_englishNotationAction->setStatusTip(
        tr("Print the notation with English keywords (Action:, Precondition:) instead of the "
           "paper's Russian ones"));
    connect(m_englishNotationAction, &QAction::toggled, this, &MainWindow::setEnglishNotation);

    m_recheckAction = new QAction(tr("&Check Whole Model"), this);
    m_recheckAction->setShortcut(QKeySequence(Qt::Key_F7));
    m_recheckAction->setStatusTip(tr("Run every consistency check again, in the background"));
    connect(m_recheckAction, &QAction::triggered, this, [this] {
        if (m_document)
            m_problems->startFullCheck(m_document->path());
    });

    m_planDebuggerAction = new QAction(tr("&Plan Debugger…"), this);
    m_planDebuggerAction->setObjectName(QStringLiteral("planDebuggerAction"));
    m_planDebuggerAction->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_P));
    m_planDebuggerAction->setStatusTip(
        tr("Plan for a goal, see why the robot plans what it plans, and explore states"));
    connect(m_planDebuggerAction, &QAction::triggered, this, [this] { showPlanDebugger(); });

    m_settingsAction = new QAction(tr("&Settings…"), this);
    m_settingsAction->setShortcut(QKeySequence::Preferences);
    m_settingsAction->setMenuRole(QAction::PreferencesRole);
    connect(m_settingsAction, &QAction::triggered, this, &MainWindow::showSettings);

    m_aboutAction = new QAction(tr("&About Sema"), this);
    m_aboutAction->setMenuRole(QAction::AboutRole);
    connect(m_aboutAction, &QAction::triggered, this, &MainWindow::showAbout);
    m_aboutQtAction = new QAction(tr("About &Qt"), this);
    m_aboutQtAction->setMenuRole(QAction::AboutQtRole);
    connect(m_aboutQtAction, &QAction::triggered, qApp, &QApplication::aboutQt);
}

void MainWindow::createEditActions()
{
    // Our own actions, not QUndoGroup's: those join "Undo" and the step with a space,
    // which reads wrong in Russian ("Отменить Создать терм").
    m_undoAction = new QAction(tr("&Undo"), this);
    m_undoAction->setShortcut(QKeySequence::Undo);
    m_undoAction->setIcon(style()->standardIcon(QStyle::SP_ArrowBack));
    m_redoAction = new QAction(tr("&Redo"), this);
    // Both, whatever the platform's default: the menu shows the first.
    m_redoAction->setShortcuts(
        {QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y)});
    m_undoAction->setEnabled(false);
    m_redoAction->setEnabled(false);
    connect(m_undoAction, &QAction::triggered, m_undoGroup, &QUndoGroup::undo);
    connect(m_redoAction, &QAction::triggered, m_undoGroup, &QUndoGroup::redo);
    connect(m_undoGroup, &QUndoGroup::canUndoChanged, m_undoAction, &QAction::setEnabled);
    connect(m_undoGroup, &QUndoGroup::canRedoChanged, m_redoAction, &QAction::setEnabled);
    connect(m_undoGroup, &QUndoGroup::undoTextChanged, this, [this](const QString &step) {
        m_undoAction->setText(step.isEmpty() ? tr("&Undo") : tr("&Undo: %1").arg(step));
        m_undoAction->setIconText(tr("Undo"));
        m_undoAction->setToolTip(step.isEmpty() ? tr("Undo") : tr("Undo: %1").arg(step));
    });
    connect(m_undoGroup, &QUndoGroup::redoTextChanged, this, [this](const QString &step) {
        m_redoAction->setText(step.isEmpty() ? tr("&Redo") : tr("&Redo: %1").arg(step));
        m_redoAction->setIconText(tr("Redo"));
        m_redoAction->setToolTip(step.isEmpty() ? tr("Redo") : tr("Redo: %1").arg(step));
    });
    m_redoAction->setIcon(style()->standardIcon(QStyle::SP_ArrowForward));
    m_undoAction->setObjectName(QStringLiteral("undoAction"));
    m_redoAction->setObjectName(QStringLiteral("redoAction"));

    m_renameAction = new QAction(tr("Re&name"), this);
    m_renameAction->setShortcut(QKeySequence(Qt::Key_F2));
    m_renameAction->setStatusTip(tr("Rename the element shown; every place that uses it follows"));
    connect(m_renameAction, &QAction::triggered, this, [this] {
        if (!currentElement().isNull())
            m_editor->startRename();
    });

    m_deleteAction = new QAction(tr("&Delete Element"), this);
    m_deleteAction->setShortcut(QKeySequence::Delete);
    // Only from the navigator: Del in a form's list or table removes a row there.
    m_deleteAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    m_navigator->addAction(m_deleteAction);
    m_deleteAction->setStatusTip(tr("Delete the selected element (Undo brings it back)"));
    connect(m_deleteAction, &QAction::triggered, this, &MainWindow::deleteCurrentElement);

    m_findAction = new QAction(tr("&Find in Navigator"), this);
    m_findAction->setShortcut(QKeySequence::Find);
    connect(m_findAction, &QAction::triggered, this, [this] {
        m_navigatorDock->show();
        m_navigatorDock->raise();
        m_navigator->focusFilter();
    });

    m_backAction = new QAction(style()->standardIcon(QStyle::SP_ArrowLeft), tr("&Back"), this);
    m_backAction->setShortcut(QKeySequence(Qt::ALT | Qt::Key_Left));
    connect(m_backAction, &QAction::triggered, this, &MainWindow::goBack);
    m_forwardAction =
        new QAction(style()->standardIcon(QStyle::SP_ArrowRight), tr("&Forward"), this);
    m_forwardAction->setShortcut(QKeySequence(Qt::ALT | Qt::Key_Right));
    connect(m_forwardAction, &QAction::triggered, this, &MainWindow::goForward);

    m_newTermAction = new QAction(Icons::constantTerm(), tr("New &Term"), this);
    m_newTermAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_T));
    connect(m_newTermAction, &QAction::triggered, this,
            [this] { createElement(ElementKind::Term); });
    m_newGroupAction = new QAction(Icons::group(), tr("New &Group"), this);
    m_newGroupAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_G));
    connect(m_newGroupAction, &QAction::triggered, this,
            [this] { createElement(ElementKind::Group); });

    struct NewInText
    {
        QString text;
        ElementKind kind;
        int ruleType;
        const char *name;
    };
    const NewInText newInText[] = {
        {tr("New &Predicate"), ElementKind::Predicate, 0, "newPredicateAction"},
        {tr("New &Logic Rule"), ElementKind::Rule, int(RuleType::Logic), "newLogicRuleAction"},
        {tr("New &Action Rule"), ElementKind::Rule, int(RuleType::Action), "newActionRuleAction"},
        {tr("New &Event Rule"), ElementKind::Rule, int(RuleType::Event), "newEventRuleAction"},
        {tr("New &Script"), ElementKind::Script, 0, "newScriptAction"},
        {tr("New Tas&k"), ElementKind::Task, 0, "newTaskAction"},
    };
    for (const NewInText &n : newInText) {
        auto *a = new QAction(n.text, this);
        a->setObjectName(QLatin1String(n.name));
        a->setStatusTip(tr("Write the new element in the paper's notation; Ctrl+Enter creates it"));
        connect(a, &QAction::triggered, this,
                [this, kind = n.kind, type = n.ruleType] { writeNewElement(kind, type); });
        m_newInTextActions << a;
    }
    m_newInTextActions[2]->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));

    const std::pair<QAction *, const char *> named[] = {
        {m_renameAction, "renameAction"},     {m_deleteAction, "deleteAction"},
        {m_findAction, "findAction"},         {m_backAction, "backAction"},
        {m_forwardAction, "forwardAction"},   {m_newTermAction, "newTermAction"},
        {m_newGroupAction, "newGroupAction"},
    };
    for (const auto &[action, name] : named)
        action->setObjectName(QLatin1String(name));
}

QDockWidget *MainWindow::addDock(QWidget *widget,
                                 const QString &title,
                                 const QString &name,
                                 Qt::DockWidgetArea area)
{
    auto *dock = new QDockWidget(title, this);
    dock->setObjectName(name);
    dock->setWidget(widget);
    addDockWidget(area, dock);
    m_docks << dock;
    return dock;
}

void MainWindow::createDocks()
{
    m_navigatorDock = addDock(m_navigator, tr("Navigator"), QStringLiteral("navigatorDock"),
                              Qt::LeftDockWidgetArea);
    QDockWidget *problems = addDock(m_problems, tr("Problems"), QStringLiteral("problemsDock"),
                                    Qt::BottomDockWidgetArea);
    QDockWidget *tables =
        addDock(m_tables, tr("Tables"), QStringLiteral("tablesDock"), Qt::BottomDockWidgetArea);
    QDockWidget *tasks =
        addDock(m_tasks, tr("Tasks"), QStringLiteral("tasksDock"), Qt::BottomDockWidgetArea);
    tabifyDockWidget(problems, tables);
    tabifyDockWidget(problems, tasks);
    // Wide rows (what, who, when) suit the bottom.
    QDockWidget *changes = addDock(m_changeHistory, tr("Change History"),
                                   QStringLiteral("changeHistoryDock"), Qt::BottomDockWidgetArea);
    tabifyDockWidget(problems, changes);
    problems->raise();
    QDockWidget *graph =
        addDock(m_graph, tr("Graph"), QStringLiteral("graphDock"), Qt::RightDockWidgetArea);
    QDockWidget *history = addDock(m_undoView, tr("Undo History"), QStringLiteral("undoDock"),
                                   Qt::RightDockWidgetArea);
    tabifyDockWidget(graph, history);
    graph->raise();
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(m_newAction);
    file->addAction(m_openAction);
    file->addAction(m_openServerAction);
    m_recentMenu = file->addMenu(tr("Recent &Files"));
    file->addAction(m_reloadAction);
    file->addSeparator();
    file->addAction(m_importAction);
    QMenu *exportMenu = file->addMenu(tr("&Export"));
    exportMenu->addAction(m_exportRobotAction);
    exportMenu->addAction(m_exportNotationAction);
    file->addAction(m_saveAsSemaAction);
    file->addSeparator();
    file->addAction(m_closeAction);
    file->addAction(m_quitAction);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    edit->addAction(m_undoAction);
    edit->addAction(m_redoAction);
    edit->addSeparator();
    QMenu *newMenu = edit->addMenu(tr("&New"));
    newMenu->addAction(m_newTermAction);
    newMenu->addAction(m_newGroupAction);
    newMenu->addSeparator();
    newMenu->addActions(m_newInTextActions);
    edit->addAction(m_renameAction);
    edit->addAction(m_deleteAction);
    edit->addSeparator();
    edit->addAction(m_findAction);
    edit->addSeparator();
    edit->addAction(m_settingsAction);

    QMenu *go = menuBar()->addMenu(tr("&Go"));
    go->addAction(m_backAction);
    go->addAction(m_forwardAction);

    QMenu *model = menuBar()->addMenu(tr("&Model"));
    model->addAction(m_recheckAction);
    model->addAction(m_tasks->runAction());
    model->addAction(m_planDebuggerAction);

    QMenu *view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget *dock : std::as_const(m_docks))
        view->addAction(dock->toggleViewAction());
    view->addSeparator();
    view->addAction(m_englishNotationAction);

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(m_aboutAction);
    help->addAction(m_aboutQtAction);

    QToolBar *tools = addToolBar(tr("Main Toolbar"));
    tools->setObjectName(QStringLiteral("mainToolBar"));
    tools->setMovable(false);
    tools->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    tools->addAction(m_openAction);
    tools->addAction(m_reloadAction);
    tools->addSeparator();
    tools->addAction(m_undoAction);
    tools->addAction(m_redoAction);
    tools->addSeparator();
    tools->addAction(m_backAction);
    tools->addAction(m_forwardAction);
    tools->addSeparator();
    tools->addAction(m_newTermAction);
    tools->addAction(m_newGroupAction);
    view->insertAction(view->actions().constFirst(), tools->toggleViewAction());

    updateRecentFilesMenu();
}

void MainWindow::updateActions()
{
    const bool open = m_document != nullptr;
    const bool editable = open && !m_document->isReadOnly();
    for (QAction *a : {m_closeAction, m_reloadAction, m_exportNotationAction, m_exportRobotAction,
                       m_recheckAction, m_findAction})
        a->setEnabled(open);
    for (QAction *a :
         {m_importAction, m_newTermAction, m_newGroupAction, m_renameAction, m_deleteAction})
        a->setEnabled(editable);
    m_saveAsSemaAction->setEnabled(open && m_document->isPaperSchema());
    m_backAction->setEnabled(m_historyPos > 0);
    m_forwardAction->setEnabled(m_historyPos >= 0 && m_historyPos + 1 < m_history.size());
}

// ---------------------------------------------------------------- settings

void MainWindow::readSettings()
{
    QSettings settings;
    if (!restoreGeometry(settings.value(GeometryKey).toByteArray()))
        resize(1280, 800);
    if (!restoreState(settings.value(StateKey).toByteArray(), StateVersion)) {
        resizeDocks({m_navigatorDock}, {320}, Qt::Horizontal);
        resizeDocks({findChild<QDockWidget *>(QStringLiteral("graphDock"))}, {360}, Qt::Horizontal);
        resizeDocks({m_docks.at(1)}, {200}, Qt::Vertical);
    }
    m_englishNotationAction->setChecked(settings.value(EnglishNotationKey, false).toBool());
}

void MainWindow::writeSettings() const
{
    QSettings settings;
    settings.setValue(GeometryKey, saveGeometry());
    settings.setValue(StateKey, saveState(StateVersion));
    settings.setValue(EnglishNotationKey, m_englishNotationAction->isChecked());
}

void MainWindow::applyPreferences()
{
    if (m_document)
        m_document->model().setUser(SettingsDialog::userName());
}

void MainWindow::showSettings()
{
    SettingsDialog dialog(this);
    if (dialog.exec() == QDialog::Accepted)
        applyPreferences();
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    writeSettings();
    event->accept();
}

void MainWindow::showError(const QString &title, const QString &text, const QString &detail)
{
    QMessageBox box(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
    box.setInformativeText(detail);
    box.exec();
}

void MainWindow::showAbout()
{
    QMessageBox box(this);
    box.setWindowTitle(tr("About Sema"));
    box.setIconPixmap(Icons::app().pixmap(64, 64));
    box.setText(tr("<h3>Sema %1</h3>"
                   "<p>An editor for the semantic model of the RB-2 service robot: its terms, "
                   "predicates, facts, rules and plans.</p>")
                    .arg(QCoreApplication::applicationVersion()));
    box.setInformativeText(tr("<p>The model, its database and its notation follow Davydov and "
                              "Platonov, Keldysh Institute of Applied Mathematics, preprint "
                              "2017-7.</p><p>Built with Qt %1.</p>")
                               .arg(QLatin1String(qVersion())));
    box.exec();
}

} // namespace sema::ui
