#include "plandebugger.h"

#include "document.h"
#include "factpicker.h"
#include "graphviz/graphviz.h"
#include "notation/apply.h"
#include "notationhighlighter.h"
#include "plansetup.h"
#include "simulationview.h"
#include "stateexplorer.h"
#include "svggraphview.h"
#include "whynotview.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QToolBar>
#include <QVBoxLayout>

namespace sema::ui {

PlanDebugger::PlanDebugger(QWidget *parent)
    : QMainWindow(parent)
    , m_setup(new PlanSetup(this))
    , m_tabs(new QTabWidget(this))
    , m_status(new QLabel(this))
    , m_warnings(new QLabel(this))
    , m_text(new QPlainTextEdit(this))
    , m_planGraph(new SvgGraphView(this))
    , m_planningGraph(new SvgGraphView(this))
    , m_mutexes(new QCheckBox(this))
    , m_planningInfo(new QLabel(this))
    , m_explorer(new StateExplorer(this))
    , m_whyNot(new WhyNotView(this))
    , m_simulation(new SimulationView(this))
    , m_progress(new QProgressBar(this))
{
    setObjectName(QStringLiteral("planDebugger"));
    setWindowIcon(QApplication::windowIcon());
    m_tabs->setObjectName(QStringLiteral("planTabs"));
    m_text->setObjectName(QStringLiteral("planText"));
    m_planGraph->setObjectName(QStringLiteral("planGraph"));
    m_planningGraph->setObjectName(QStringLiteral("planningGraph"));
    m_text->setReadOnly(true);
    m_text->setLineWrapMode(QPlainTextEdit::NoWrap);
    new NotationHighlighter(m_text->document());
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_warnings->setWordWrap(true);
    m_warnings->setStyleSheet(QStringLiteral("color: #9a6700"));
    m_warnings->hide();
    m_planningInfo->setWordWrap(true);
    m_progress->setMaximumWidth(220);
    m_progress->setRange(0, 0);
    m_progress->hide();

    auto *planPage = new QWidget(this);
    auto *planLayout = new QVBoxLayout(planPage);
    planLayout->addWidget(m_status);
    planLayout->addWidget(m_warnings);
    planLayout->addWidget(m_text, 1);
    m_tabs->addTab(planPage, QString());
    m_tabs->addTab(m_planGraph, QString());
    auto *graphPage = new QWidget(this);
    auto *graphLayout = new QVBoxLayout(graphPage);
    auto *graphBar = new QHBoxLayout;
    graphBar->addWidget(m_mutexes);
    graphBar->addWidget(m_planningInfo, 1);
    graphLayout->addLayout(graphBar);
    graphLayout->addWidget(m_planningGraph, 1);
    m_tabs->addTab(graphPage, QString());
    m_tabs->addTab(m_whyNot, QString());
    m_tabs->addTab(m_explorer, QString());
    m_tabs->addTab(m_simulation, QString());
    setCentralWidget(m_tabs);

    auto *setupDock = new QDockWidget(this);
    setupDock->setObjectName(QStringLiteral("planSetupDock"));
    setupDock->setWidget(m_setup);
    setupDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    addDockWidget(Qt::LeftDockWidgetArea, setupDock);
    statusBar()->addPermanentWidget(m_progress);

    createActions();
    connect(m_setup, &PlanSetup::changed, this, &PlanDebugger::setupChanged);
    connect(m_mutexes, &QCheckBox::toggled, this, &PlanDebugger::showPlanningGraph);
    connect(m_planGraph, &SvgGraphView::nodeClicked, this, [this](const QString &id) {
        if (m_report)
            openNode(m_report->planGraph, id);
    });
    connect(m_planningGraph, &SvgGraphView::nodeClicked, this, [this](const QString &id) {
        if (m_report)
            openNode(m_mutexes->isChecked() ? m_report->planningGraphMutexes
                                            : m_report->planningGraph,
                     id);
    });
    for (SvgGraphView *view : {m_planGraph, m_planningGraph}) {
        view->setContextMenuPolicy(Qt::CustomContextMenu);
        connect(view, &QWidget::customContextMenuRequested, this, [this, view](const QPoint &pos) {
            if (QMenu *menu = nodeMenu(view->nodeAt(pos), view == m_planningGraph, this)) {
                menu->setAttribute(Qt::WA_DeleteOnClose);
                menu->popup(view->viewport()->mapToGlobal(pos));
            }
        });
    }
    connect(m_explorer, &StateExplorer::openRequested, this, &PlanDebugger::openRequested);
    connect(m_whyNot, &WhyNotView::openRequested, this, &PlanDebugger::openRequested);
    connect(m_tabs, &QTabWidget::currentChanged, this, &PlanDebugger::updateActions);
    retranslate();
    resize(1280, 800);
    // Where the user left the window and its panel.
    const QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("planDebugger/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("planDebugger/state")).toByteArray());
    showReport();
}

PlanDebugger::~PlanDebugger()
{
    if (isVisible()) // Sema quits with the window open
        saveLayout();
    m_workers.cancelAll(true);
}

void PlanDebugger::saveLayout() const
{
    QSettings settings;
    settings.setValue(QStringLiteral("planDebugger/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("planDebugger/state"), saveState());
}

void PlanDebugger::createActions()
{
    m_planAction = new QAction(this);
    m_planAction->setObjectName(QStringLiteral("planAction"));
    m_planAction->setShortcut(QKeySequence(Qt::Key_F5));
    connect(m_planAction, &QAction::triggered, this, &PlanDebugger::plan);
    m_cancelAction = new QAction(this);
    m_cancelAction->setShortcut(QKeySequence(Qt::Key_Escape));
    connect(m_cancelAction, &QAction::triggered, this, &PlanDebugger::cancel);
    m_saveScript = new QAction(this);
    m_saveScript->setShortcut(QKeySequence::Save);
    connect(m_saveScript, &QAction::triggered, this, [this] {
        if (Status s = saveAsScript(); !s)
            QMessageBox::warning(this, m_saveScript->text().remove(QLatin1Char('&')), s.error());
    });
    m_saveTask = new QAction(this);
    m_saveTask->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    connect(m_saveTask, &QAction::triggered, this, [this] {
        if (Status s = saveAsTask({}); !s)
            QMessageBox::warning(this, m_saveTask->text().remove(QLatin1Char('&')), s.error());
    });
    m_copyPlan = new QAction(this);
    m_copyPlan->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_C));
    connect(m_copyPlan, &QAction::triggered, this, &PlanDebugger::copyPlan);
    m_exportSvg = new QAction(this);
    connect(m_exportSvg, &QAction::triggered, this, [this] { exportGraph(false); });
    m_exportPng = new QAction(this);
    connect(m_exportPng, &QAction::triggered, this, [this] { exportGraph(true); });

    QToolBar *bar = addToolBar(QString());
    bar->setObjectName(QStringLiteral("planToolBar"));
    bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    m_planAction->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    m_cancelAction->setIcon(style()->standardIcon(QStyle::SP_BrowserStop));
    m_saveScript->setIcon(style()->standardIcon(QStyle::SP_DialogSaveButton));
    for (QAction *a : {m_planAction, m_cancelAction})
        bar->addAction(a);
    bar->addSeparator();
    for (QAction *a : {m_saveScript, m_saveTask, m_copyPlan})
        bar->addAction(a);
    bar->addSeparator();
    bar->addAction(m_exportSvg);
    bar->addAction(m_exportPng);
}

void PlanDebugger::setDocument(Document *document)
{
    m_workers.cancelAll(false);
    m_current = 0;
    m_document = document;
    m_report.reset();
    m_stale = false;
    m_setup->setDocument(document);
    m_explorer->setDocument(document);
    m_whyNot->setDocument(document);
    if (!document)
        m_simulation->clear();
    else
        m_simulation->setNotationLanguage(document->notationLanguage());
    setupChanged();
    showReport();
}

// The views that work on the goal and context follow the setup.
void PlanDebugger::setupChanged()
{
    m_explorer->setContext(m_setup->context());
    m_whyNot->setContext(m_setup->context(), m_setup->goals());
    if (m_document && !m_setup->goals().isEmpty())
        m_simulation->setRequest(m_document->path(), m_setup->context(), m_setup->goals());
    else
        m_simulation->clear();
    updateActions();
}

void PlanDebugger::modelChanged(bool planningInputs)
{
    // A plan does not depend on the Scripts and Tasks (saving one is an edit).
    if (planningInputs) {
        m_stale = m_report.has_value();
        m_changedWhilePlanning = isPlanning();
    }
    if (!isVisible()) { // the choices are read again when it is shown
        m_refreshOnShow = true;
        return;
    }
    m_refreshOnShow = false;
    m_setup->refresh();
    m_whyNot->refresh();
    setupChanged(); // a group or a goal's term may be gone
    showReport();
}

PlanRequest PlanDebugger::request() const
{
    PlanRequest r;
    r.databasePath = m_document ? m_document->path() : QString();
    r.context = m_setup->context();
    r.goals = m_setup->goals();
    r.name = m_setup->planName();
    if (m_document)
        r.language = m_document->notationLanguage();
    return r;
}

void PlanDebugger::plan()
{
    if (!m_document)
        return;
    if (m_setup->goals().isEmpty()) {
        m_status->setText(tr("Add a goal first: the facts the plan must make true."));
        return;
    }
    m_workers.cancelAll(false);
    const PlanRequest req = request();
    m_planned = req;
    m_changedWhilePlanning = false;
    // The worker posts to this window; WorkerThreads joins it before the
    // QObject goes, and ~QObject drops what is still queued.
    m_current = m_workers.start(
        QStringLiteral("sema-plan"), [this, req](quint64 id, const std::atomic_bool &cancel) {
            PlanReport report = runPlanJob(req, &cancel, [&](const QString &stage, int level) {
                QMetaObject::invokeMethod(
                    this, [this, id, stage, level] { onProgress(id, stage, level); },
                    Qt::QueuedConnection);
            });
            QMetaObject::invokeMethod(
                this,
                [this, id, report = std::move(report)]() mutable {
                    onFinished(id, std::move(report));
                },
                Qt::QueuedConnection);
        });
    m_progress->show();
    m_status->setText(tr("Planning…"));
    statusBar()->showMessage(tr("Planning… (Esc cancels)"));
    updateActions();
}

void PlanDebugger::planTask(Id task)
{
    if (m_setup->loadTask(task))
        plan();
}

void PlanDebugger::cancel()
{
    if (m_current == 0)
        return;
    m_workers.cancelAll(false);
    m_current = 0;
    m_progress->hide();
    statusBar()->showMessage(tr("Planning was cancelled."), 6000);
    showReport();
}

void PlanDebugger::onProgress(quint64 id, const QString &stage, int level)
{
    if (id != m_current)
        return;
    statusBar()->showMessage(
        stage == QLatin1String("ground")
            ? tr("Grounding the rules…")
            : tr("Planning: level %1 of the planning graph… (Esc cancels)").arg(level));
}

void PlanDebugger::onFinished(quint64 id, PlanReport report)
{
    m_workers.reap(id);
    if (id != m_current)
        return;
    m_current = 0;
    m_progress->hide();
    statusBar()->clearMessage();
    m_report = std::move(report);
    m_reportRequest = m_planned;
    m_stale = m_changedWhilePlanning; // the worker read the model as it was when planning began
    QList<std::pair<Id, QList<Id>>> steps;
    for (const PlanReport::Step &s : m_report->steps)
        steps.append({s.rule, s.terms});
    m_explorer->setPlan(steps);
    // No plan: the Why Not? tab says which goal facts cannot hold, and why.
    if (!m_report->found() && m_report->error.isEmpty() &&
        m_report->outcome != reason::PlanResult::Outcome::Cancelled)
        m_whyNot->explainGoals(m_reportRequest.context, m_reportRequest.goals);
    showReport();
    Q_EMIT planFinished(m_report->found());
}

void PlanDebugger::showReport()
{
    const bool has = m_report.has_value();
    if (isPlanning()) {
        updateActions();
        return;
    }
    if (!has) {
        m_status->setText(m_document ? tr("Choose a task, or a context and a goal, then Plan (F5).")
                                     : tr("Open a model to plan in it."));
        m_text->clear();
        m_warnings->hide();
        m_planGraph->clear();
        m_planningGraph->clear();
        m_planningInfo->clear();
        updateActions();
        return;
    }
    const PlanReport &r = *m_report;
    QString status = outcomeText(r);
    if (!r.found() && r.error.isEmpty() && r.outcome != reason::PlanResult::Outcome::Cancelled)
        status += QLatin1Char(' ') + tr("The Why Not? tab says why.");
    if (m_stale)
        status += QLatin1Char(' ') + tr("(the model changed since: Plan again to update)");
    m_status->setText(status);
    m_warnings->setVisible(!r.warnings.isEmpty());
    m_warnings->setText(r.warnings.join(QLatin1Char('\n')));
    m_text->setPlainText(r.text);
    if (r.found())
        showGraph(m_planGraph, r.planGraph);
    else
        m_planGraph->clear();
    showPlanningGraph();
    updateActions();
}

void PlanDebugger::showPlanningGraph()
{
    if (!m_report || m_report->planningGraph.graph.dot.isEmpty()) {
        m_planningGraph->clear();
        m_planningInfo->setText(m_report ? tr("No planning graph was built: a goal can never hold.")
                                         : QString());
        return;
    }
    const PlanReport &r = *m_report;
    showGraph(m_planningGraph, m_mutexes->isChecked() ? r.planningGraphMutexes : r.planningGraph);
    QString info = tr("%n level(s) built", nullptr, r.graphLevels);
    info +=
        r.levelOff >= 0 ? QStringLiteral("; ") + tr("levels off at %1").arg(r.levelOff) : QString();
    info += QStringLiteral("; ") + tr("ground: %1 facts, %2 actions; only what leads to the goal "
                                      "is drawn")
                                       .arg(r.groundFacts)
                                       .arg(r.groundActions);
    m_planningInfo->setText(info);
}

void PlanDebugger::showGraph(SvgGraphView *view, const DrawnGraph &graph)
{
    Result<QByteArray> svg = renderSvg(graph.graph.dot);
    if (!svg) {
        view->clear();
        m_status->setText(m_status->text() + QLatin1Char('\n') +
                          tr("The graph could not be drawn: %1").arg(svg.error()));
        return;
    }
    if (Status s = view->setSvg(*svg, graph.graph.nodeIds); !s)
        m_status->setText(m_status->text() + QLatin1Char('\n') + s.error());
}

void PlanDebugger::openNode(const DrawnGraph &graph, const QString &nodeId)
{
    const GraphTarget t = graph.targets.value(nodeId);
    if (t.element.kind != check::Kind::Model)
        Q_EMIT openRequested(t.element);
}

QMenu *PlanDebugger::nodeMenu(const QString &nodeId, bool planning, QWidget *parent)
{
    if (!m_report || nodeId.isEmpty())
        return nullptr;
    const DrawnGraph &graph = !planning                ? m_report->planGraph
                              : m_mutexes->isChecked() ? m_report->planningGraphMutexes
                                                       : m_report->planningGraph;
    const auto it = graph.targets.constFind(nodeId);
    if (it == graph.targets.cend() || it->element.kind == check::Kind::Model)
        return nullptr;
    const GraphTarget t = *it;
    auto *menu = new QMenu(parent);
    menu->addAction(tr("Open %1").arg(t.text),
                    [this, element = t.element] { Q_EMIT openRequested(element); });
    if (t.element.kind == check::Kind::Rule)
        menu->addAction(tr("Why Not? for %1").arg(t.text), [this, t] {
            m_tabs->setCurrentIndex(WhyNotTab);
            m_whyNot->explainRule(t.element.id, t.terms);
        });
    if (!t.terms.isEmpty() && m_document) {
        menu->addSeparator();
        for (Id term : t.terms)
            menu->addAction(tr("Open term %1").arg(m_document->termName(term)), [this, term] {
                Q_EMIT openRequested({check::Kind::Term, term, 0});
            });
    }
    return menu;
}

void PlanDebugger::exportGraph(bool png)
{
    SvgGraphView *view = m_tabs->currentIndex() == PlanningGraphTab ? m_planningGraph : m_planGraph;
    if (!view->hasGraph() || !m_report)
        return;
    const QString base =
        m_report->name +
        (view == m_planningGraph ? QStringLiteral("-") + tr("planning-graph") : QString());
    view->exportWithDialog(png, base);
}

Status PlanDebugger::saveAsScript(const QString &name)
{
    if (!m_document || !m_report || !m_report->found())
        return Error{tr("There is no plan to save: plan first.")};
    if (m_document->isReadOnly())
        return Error{m_document->readOnlyReason()};
    const QString wanted = name.isEmpty() ? m_report->name : name;
    if (m_document->model().scriptId(wanted))
        return Error{tr("A script named “%1” exists already: choose another name.").arg(wanted)};
    // The text is the plan as the notation prints it: its first line names it.
    QString text = m_report->text;
    const qsizetype colon = text.indexOf(QLatin1Char(':'));
    const qsizetype nameAt = text.indexOf(m_report->name, colon);
    if (colon < 0 || nameAt < 0)
        return Error{tr("The plan's text has no name to replace.")};
    text.replace(nameAt, m_report->name.size(), wanted);
    Result<Edit> edit =
        notation::applyDefinition(m_document->model(), notation::ElementType::Script, 0, text);
    if (Status s = m_document->perform(edit); !s)
        return s;
    statusBar()->showMessage(tr("Saved the plan as script %1.").arg(wanted), 6000);
    return {};
}

Status PlanDebugger::saveAsTask(const QString &name)
{
    if (!m_document)
        return Error{tr("No model is open.")};
    if (m_document->isReadOnly())
        return Error{m_document->readOnlyReason()};
    const QList<reason::Fact> goals = m_setup->goals();
    if (goals.isEmpty())
        return Error{tr("A task needs a goal: add the facts the plan must make true.")};
    QString wanted = name;
    if (wanted.isEmpty()) {
        // The plan's name, when the plan is for this goal.
        const QString base =
            m_report && m_reportRequest.goals == goals ? m_report->name : tr("Task");
        wanted = base;
        for (int k = 2; m_document->model().taskId(wanted); ++k)
            wanted = base + QStringLiteral("-%1").arg(k);
    }
    if (m_document->model().taskId(wanted))
        return Error{tr("A task named “%1” exists already: choose another name.").arg(wanted)};
    Model &m = m_document->model();
    // A goal no prop states yet needs a new prop: all in one edit, one undo step.
    Status s = m_document->perform(
        m.edit(Model::tr("Create task %1").arg(wanted), [&](Writer &) -> Result<Id> {
            Task t;
            t.name = wanted;
            t.context = m_setup->context();
            for (const reason::Fact &f : goals) {
                const Result<Id> prop = FactPicker::propFor(m, f.predicate, f.terms);
                if (!prop)
                    return Error{prop.error()};
                t.goal << *prop;
            }
            Result<Edit> created = m.createTask(t);
            if (!created)
                return Error{created.error()};
            return created->id;
        }));
    if (s)
        statusBar()->showMessage(tr("Saved the goal and context as task %1.").arg(wanted), 6000);
    return s;
}

void PlanDebugger::copyPlan() const
{
    if (m_report && m_report->found())
        QApplication::clipboard()->setText(m_report->text);
}

void PlanDebugger::updateActions()
{
    const bool found = m_report && m_report->found();
    const bool writable = m_document && !m_document->isReadOnly();
    m_planAction->setEnabled(m_document && !isPlanning());
    m_cancelAction->setEnabled(isPlanning());
    m_saveScript->setEnabled(found && writable && !m_stale);
    m_saveTask->setEnabled(writable && !m_setup->goals().isEmpty());
    m_copyPlan->setEnabled(found);
    const int tab = m_tabs->currentIndex();
    const bool graph = (tab == PlanGraphTab && m_planGraph->hasGraph()) ||
                       (tab == PlanningGraphTab && m_planningGraph->hasGraph());
    m_exportSvg->setEnabled(graph);
    m_exportPng->setEnabled(graph);
}

void PlanDebugger::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        showReport();
    }
    QMainWindow::changeEvent(event);
}

void PlanDebugger::closeEvent(QCloseEvent *event)
{
    cancel();
    m_simulation->cancelMonteCarlo();
    saveLayout();
    QMainWindow::closeEvent(event);
}

void PlanDebugger::showEvent(QShowEvent *event)
{
    QMainWindow::showEvent(event);
    if (m_refreshOnShow)
        modelChanged(false); // staleness was noted when the edit was made
}

void PlanDebugger::retranslate()
{
    setWindowTitle(tr("Plan Debugger"));
    if (auto *dock = findChild<QDockWidget *>(QStringLiteral("planSetupDock")))
        dock->setWindowTitle(tr("Goal and Context"));
    m_tabs->setTabText(PlanTab, tr("Plan"));
    m_tabs->setTabText(PlanGraphTab, tr("Plan Graph"));
    m_tabs->setTabText(PlanningGraphTab, tr("Planning Graph"));
    m_tabs->setTabText(WhyNotTab, tr("Why Not?"));
    m_tabs->setTabText(StateTab, tr("State Explorer"));
    m_tabs->setTabText(SimulationTab, tr("Simulation"));
    m_mutexes->setText(tr("Show &mutexes"));
    m_mutexes->setToolTip(tr("Join the pairs of drawn facts (and actions) that cannot hold (or be "
                             "done) together at a level"));
    m_planAction->setText(tr("&Plan"));
    m_planAction->setToolTip(tr("Plan for the goal in the context (F5)"));
    m_cancelAction->setText(tr("&Cancel"));
    m_cancelAction->setToolTip(tr("Stop planning (Esc)"));
    m_saveScript->setText(tr("Save as &Script"));
    m_saveScript->setToolTip(
        tr("Save the plan as a Script of the model, one undoable edit (Ctrl+S)"));
    m_saveTask->setText(tr("Save as &Task"));
    m_saveTask->setToolTip(
        tr("Save the goal and the context as a Task, the model's regression test (Ctrl+Shift+S)"));
    m_copyPlan->setText(tr("&Copy Plan"));
    m_copyPlan->setToolTip(tr("Copy the plan in the paper's notation (Ctrl+Shift+C)"));
    m_exportSvg->setText(tr("Export S&VG…"));
    m_exportPng->setText(tr("Export P&NG…"));
    if (QToolBar *bar = findChild<QToolBar *>(QStringLiteral("planToolBar")))
        bar->setWindowTitle(tr("Plan"));
}

} // namespace sema::ui
