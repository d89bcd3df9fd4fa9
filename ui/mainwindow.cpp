#include "mainwindow.h"

#include "classgraph.h"
#include "document.h"
#include "elementeditor.h"
#include "fieldundo.h"
#include "icons.h"
#include "navigator.h"
#include "navigatorpage.h"
#include "problemsdock.h"
#include "settingsdialog.h"
#include "store/changeset.h"
#include "store/database.h"
#include "summaryview.h"
#include "tableinspector.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFrame>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QStyle>
#include <QTimer>
#include <QToolBar>
#include <QUndoGroup>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

namespace sema::ui {

namespace {

const QString GeometryKey = QStringLiteral("mainWindow/geometry");
const QString StateKey = QStringLiteral("mainWindow/state");
const QString EnglishNotationKey = QStringLiteral("notation/english");

constexpr int StatusMessageMs = 6000;
// Version 2: the editor's docks (Problems, Graph, Tables, Undo History).
constexpr int StateVersion = 2;
constexpr int MaxHistory = 100;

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
    , m_graph(new ClassGraphWidget(this))
    , m_tables(new TableInspector(this))
    , m_undoGroup(new QUndoGroup(this))
    , m_undoView(new QUndoView(m_undoGroup, this))
    , m_fieldUndo(new FieldUndo(this))
    , m_readOnlyLabel(new QLabel(this))
    , m_problemCounts(new QLabel(this))
{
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
    statusBar()->addPermanentWidget(m_readOnlyLabel);

    createActions();
    createDocks();
    createMenus();

    connect(m_navigator, &Navigator::elementSelected, this, &MainWindow::showElement);
    connect(m_navigator, &Navigator::superclassDropped, this, &MainWindow::onSuperclassDropped);
    connect(m_summary, &SummaryView::openRequested, this, &MainWindow::showOpenDialog);
    connect(m_editor, &ElementEditor::openElement, this, &MainWindow::openElement);
    connect(m_graph, &ClassGraphWidget::termActivated, this, [this](Id term) {
        openElement({ElementKind::Term, term});
    });
    connect(m_problems, &ProblemsWidget::problemActivated, this, &MainWindow::openProblem);
    connect(m_problems, &ProblemsWidget::countsChanged, this, [this](int errors, int warnings) {
        m_problemCounts->setText(tr("%n error(s)", nullptr, errors) + QStringLiteral(", ") +
                                 tr("%n warning(s)", nullptr, warnings));
    });
    connect(m_bannerButton, &QPushButton::clicked, this, &MainWindow::showSaveAsSemaDialog);
    connect(m_undoGroup, &QUndoGroup::cleanChanged, this, [this] { updateTitle(); });

    readSettings();
    updateTitle();
    updateActions();
    statusBar()->showMessage(tr("Open a model with File ▸ Open… or drop a .db file here."));
}

MainWindow::~MainWindow()
{
    // The views refer to the document: detach them before it goes.
    setDocument(nullptr);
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
    m_redoAction->setShortcut(QKeySequence::Redo);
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
    tabifyDockWidget(problems, tables);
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
        resizeDocks({m_docks.at(3)}, {360}, Qt::Horizontal);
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

// ---------------------------------------------------------------- document

void MainWindow::setDocument(std::unique_ptr<Document> document)
{
    m_problems->clear();
    m_navigator->setDocument(nullptr);
    m_editor->setDocument(nullptr);
    m_summary->setDocument(nullptr);
    m_graph->setModel(nullptr);
    m_tables->setDatabase(nullptr);
    if (m_document)
        m_undoGroup->removeStack(m_document->undoStack());
    m_document = std::move(document);
    m_history.clear();
    m_historyPos = -1;
    m_central->setCurrentWidget(m_summary);
    if (m_document) {
        m_document->setNotationLanguage(m_englishNotationAction->isChecked()
                                            ? notation::Language::English
                                            : notation::Language::Russian);
        applyPreferences();
        m_undoGroup->addStack(m_document->undoStack());
        m_undoGroup->setActiveStack(m_document->undoStack());
        connect(m_document.get(), &Document::changed, this, &MainWindow::onDocumentChanged);
        connect(m_document.get(), &Document::editFailed, this, [this](const QString &message) {
            showError(tr("Cannot Undo or Redo"), tr("The model file refused the change."), message);
        });
        m_summary->setDocument(m_document.get());
        m_editor->setDocument(m_document.get());
        m_navigator->setDocument(m_document.get());
        m_graph->setModel(&m_document->model());
        m_tables->setDatabase(&m_document->database());
        m_problems->startFullCheck(m_document->path());
    }
    const bool showBanner = m_document && m_document->isReadOnly();
    m_banner->setVisible(showBanner);
    if (showBanner) {
        m_bannerText->setText(m_document->readOnlyReason());
        m_bannerButton->setVisible(m_document->isPaperSchema());
    }
    m_problemCounts->clear();
    updateTitle();
    updateActions();
}

void MainWindow::showInGraph(const ElementRef &element)
{
    // The terms the element is about: a term itself, a predicate's slot types, a
    // rule's parameter types (and fixed constants); other elements show the hint.
    QList<Id> terms;
    QString title;
    const Model &m = m_document->model();
    if (element.kind == ElementKind::Term) {
        terms << element.id;
    } else if (element.kind == ElementKind::Predicate) {
        if (const std::optional<Predicate> p = m.predicate(element.id)) {
            terms = p->slots;
            title = p->name;
        }
    } else if (element.kind == ElementKind::Rule) {
        if (const std::optional<Rule> r = m.rule(element.id)) {
            for (const RuleParam &param : r->params)
                terms << param.typeTermId;
            title = r->name;
        }
    }
    terms.removeAll(0);
    m_graph->showTerms(terms, title);
}

void MainWindow::onDocumentChanged(const ChangeSet &changes, bool forward)
{
    // Every edit, in order: the checker's incremental update must see each one.
    m_problems->applyEdit(changes, forward);
    m_fieldUndo->typingRecorded();
    m_changedParts |= m_document->partsOf(changes);
    // The views read the model again once the edit (and any others queued) is done:
    // never from inside the widget that made the edit.
    if (m_refreshPending)
        return;
    m_refreshPending = true;
    QTimer::singleShot(0, this, &MainWindow::refreshViews);
}

void MainWindow::refreshViews()
{
    m_refreshPending = false;
    const Document::Parts changed = std::exchange(m_changedParts, {});
    if (!m_document)
        return;
    m_navigator->refresh(changed);
    const ElementRef shown = currentElement();
    if (!shown.isNull())
        m_editor->refresh();
    m_summary->refresh();
    if (!shown.isNull())
        showInGraph(shown); // a rule's parameter types may have changed
    else
        m_graph->refresh();
    m_tables->refresh();
    updateTitle();
}

void MainWindow::updateTitle()
{
    const bool open = m_document != nullptr;
    m_readOnlyLabel->setVisible(open && m_document->isReadOnly());
    if (!open) {
        setWindowFilePath({});
        setWindowTitle(QStringLiteral("Sema"));
        setWindowModified(false);
        return;
    }
    setWindowFilePath(m_document->path());
    setWindowTitle(tr("%1[*] — Sema").arg(m_document->fileName()));
    // Every edit is already in the file: "modified" means changed since it was opened.
    setWindowModified(!m_document->undoStack()->isClean());
}

// ---------------------------------------------------------------- elements

ElementRef MainWindow::currentElement() const
{
    return m_central->currentWidget() == m_editor ? m_editor->element() : ElementRef{};
}

void MainWindow::showElement(const ElementRef &element)
{
    // Switching the central page moves the keyboard focus, and a list that gets the
    // focus selects its first row: that selection arrives here while the switch is
    // still under way. It is kept and shown once the switch is done.
    m_pendingElement = element;
    if (m_showingElement)
        return;
    m_showingElement = true;
    ElementRef shown;
    do {
        shown = m_pendingElement;
        if (!m_document || shown.isNull()) {
            m_central->setCurrentWidget(m_summary);
        } else {
            m_editor->showElement(shown);
            m_central->setCurrentWidget(m_editor);
            showInGraph(shown);
        }
    } while (!(shown == m_pendingElement));
    m_showingElement = false;
    if (!shown.isNull() && !m_walkingHistory) {
        if (m_historyPos < 0 || !(m_history.value(m_historyPos) == shown)) {
            m_history.resize(m_historyPos + 1);
            m_history << shown;
            if (m_history.size() > MaxHistory)
                m_history.removeFirst();
            m_historyPos = m_history.size() - 1;
        }
    }
    updateActions();
}

void MainWindow::openElement(const ElementRef &element)
{
    if (!m_document || element.isNull())
        return;
    // A new element is in the lists only once they have been read again.
    if (m_refreshPending)
        refreshViews();
    // The navigator's selection shows it; when no row can (a deleted element), show it anyway.
    if (!m_navigator->selectElement(element) || !(currentElement() == element))
        showElement(element);
}

void MainWindow::goBack()
{
    if (m_historyPos <= 0)
        return;
    m_walkingHistory = true;
    openElement(m_history[--m_historyPos]);
    m_walkingHistory = false;
    updateActions();
}

void MainWindow::goForward()
{
    if (m_historyPos < 0 || m_historyPos + 1 >= m_history.size())
        return;
    m_walkingHistory = true;
    openElement(m_history[++m_historyPos]);
    m_walkingHistory = false;
    updateActions();
}

void MainWindow::openProblem(const check::ElementRef &element, const check::Field &field)
{
    if (!m_document)
        return;
    ElementRef target;
    check::Field focus = field;
    switch (element.kind) {
    case check::Kind::Model:
        m_central->setCurrentWidget(m_summary);
        return;
    case check::Kind::Term:
        target = {ElementKind::Term, element.id};
        break;
    case check::Kind::Predicate:
        target = {ElementKind::Predicate, element.id};
        break;
    case check::Kind::Group:
        target = {ElementKind::Group, element.id};
        if (element.member != 0)
            focus = {check::Part::Member, element.member, 0};
        break;
    case check::Kind::Prop: {
        // A prop has no editor of its own: the first group it is in, else its first term.
        const QList<Membership> in = m_document->membershipsOfProp(element.id);
        if (!in.isEmpty()) {
            target = {ElementKind::Group, in.first().groupId};
            focus = {check::Part::Member, element.id, 0};
        } else if (std::optional<Prop> p = m_document->model().prop(element.id);
                   p && !p->terms.isEmpty()) {
            target = {ElementKind::Term, p->terms.first()};
            focus = {};
        }
        break;
    }
    case check::Kind::Rule:
        target = {ElementKind::Rule, element.id};
        break;
    case check::Kind::Script:
        target = {ElementKind::Script, element.id};
        break;
    case check::Kind::Task:
        target = {ElementKind::Task, element.id};
        break;
    }
    if (target.isNull())
        return;
    openElement(target);
    m_editor->focusField(focus);
}

bool MainWindow::deleteCurrentElement()
{
    const ElementRef e = currentElement();
    if (!m_document || m_document->isReadOnly() || e.isNull())
        return false;
    Model &m = m_document->model();
    Result<Edit> edit = Error{QString()};
    switch (e.kind) {
    case ElementKind::Term:
        edit = m.deleteTerm(e.id);
        break;
    case ElementKind::Predicate:
        edit = m.deletePredicate(e.id);
        break;
    case ElementKind::Group:
        edit = m.deleteGroup(e.id);
        break;
    case ElementKind::Rule:
        edit = m.deleteRule(e.id);
        break;
    case ElementKind::Script:
        edit = m.deleteScript(e.id);
        break;
    case ElementKind::Task:
        edit = m.deleteTask(e.id);
        break;
    case ElementKind::None:
        return false;
    }
    if (Status s = m_document->perform(edit); !s) {
        showError(tr("Cannot Delete"), tr("The element was not deleted."), s.error());
        return false;
    }
    statusBar()->showMessage(
        tr("%1. Undo (%2) brings it back.")
            .arg(edit->description, m_undoAction->shortcut().toString(QKeySequence::NativeText)),
        StatusMessageMs);
    return true;
}

void MainWindow::onSuperclassDropped(Id child, Id oldParent, Id parent, bool move)
{
    if (!m_document || child == parent)
        return;
    Model &m = m_document->model();
    Result<Edit> edit = Error{QString()};
    if (move && oldParent != 0 && oldParent != parent) {
        edit = m.edit(tr("Move %1 from %2 to %3")
                          .arg(m_document->termName(child), m_document->termName(oldParent),
                               m_document->termName(parent)),
                      [&](Writer &) -> Result<Id> {
                          if (Result<Edit> add = m.addSuperclass(child, parent); !add)
                              return Error{add.error()};
                          if (Result<Edit> remove = m.removeSuperclass(child, oldParent); !remove)
                              return Error{remove.error()};
                          return child;
                      });
    } else {
        edit = m.addSuperclass(child, parent);
    }
    if (Status s = m_document->perform(edit); !s)
        showError(tr("Cannot Classify"),
                  tr("%1 was not made a subclass of %2.")
                      .arg(m_document->termName(child), m_document->termName(parent)),
                  s.error());
    else
        statusBar()->showMessage(edit->description, StatusMessageMs);
}

void MainWindow::createElement(ElementKind kind)
{
    if (!m_document || m_document->isReadOnly())
        return;
    Model &m = m_document->model();
    // A new element gets a free name and opens with its name selected, ready to type over.
    const QString base = kind == ElementKind::Term ? tr("New-term") : tr("New-group");
    QString name = base;
    for (int n = 2;
         kind == ElementKind::Term ? m.termId(name).has_value() : m.groupId(name).has_value(); ++n)
        name = QStringLiteral("%1-%2").arg(base).arg(n);
    Result<Edit> edit = Error{QString()};
    if (kind == ElementKind::Term) {
        // Under the term shown, when one is: that is where a new term usually goes.
        const ElementRef shown = currentElement();
        const Id parent = shown.kind == ElementKind::Term ? shown.id : RootTermId;
        edit = m.edit(tr("Create term %1").arg(name), [&](Writer &) -> Result<Id> {
            Result<Edit> created = m.createTerm(name);
            if (!created)
                return Error{created.error()};
            if (Result<Edit> e = m.addSuperclass(created->id, parent); !e)
                return Error{e.error()};
            return created->id;
        });
    } else {
        edit = m.createGroup(name);
    }
    if (Status s = m_document->perform(edit); !s) {
        showError(tr("Cannot Create"), tr("The element was not created."), s.error());
        return;
    }
    refreshViews();
    openElement({kind, edit->id});
    m_editor->startRename();
}

void MainWindow::writeNewElement(ElementKind kind, int ruleType)
{
    if (!m_document || m_document->isReadOnly())
        return;
    m_navigator->page(Navigator::pageOf(kind))->clearSelection();
    m_central->setCurrentWidget(m_editor);
    m_editor->showNew(kind, ruleType);
}

void MainWindow::setEnglishNotation(bool english)
{
    if (!m_document)
        return;
    m_document->setNotationLanguage(english ? notation::Language::English
                                            : notation::Language::Russian);
    m_editor->refresh();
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
