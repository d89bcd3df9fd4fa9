#include "simulationview.h"

#include "formutil.h"
#include "montecarlochart.h"
#include "simtimeline.h"
#include "simulationmodels.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QClipboard>
#include <QDir>
#include <QEvent>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QSplitter>
#include <QStyle>
#include <QTabWidget>
#include <QToolBar>
#include <QTreeView>
#include <QVBoxLayout>

#include <algorithm>
#include <limits>

namespace sema::ui {

using sim::Kind;

namespace {

constexpr int MaxRuns = 100000;

// Continue stops at what a user debugging a plan wants to look at.
bool stopsContinue(Kind k)
{
    return sim::isMarked(k);
}

} // namespace

SimulationView::SimulationView(QWidget *parent)
    : QWidget(parent)
    , m_toolbar(new QToolBar(this))
    , m_runAction(new QAction(this))
    , m_stepAction(new QAction(this))
    , m_continueAction(new QAction(this))
    , m_endAction(new QAction(this))
    , m_restartAction(new QAction(this))
    , m_exportAction(new QAction(this))
    , m_copyAction(new QAction(this))
    , m_seedLabel(new QLabel(this))
    , m_seed(new QSpinBox(this))
    , m_maxReplansLabel(new QLabel(this))
    , m_maxReplans(new QSpinBox(this))
    , m_scriptsFirst(new QCheckBox(this))
    , m_status(new QLabel(this))
    , m_message(new QLabel(this))
    , m_tabs(new QTabWidget(this))
    , m_timelineArea(new QScrollArea(this))
    , m_timeline(new SimTimeline(this))
    , m_trace(new sim::TraceModel(this))
    , m_traceView(new QTreeView(this))
    , m_state(new sim::StateModel(this))
    , m_stateFilter(new sim::StateFilter(this))
    , m_stateFilterEdit(new QLineEdit(this))
    , m_differences(new QCheckBox(this))
    , m_stateView(new QTreeView(this))
    , m_runsLabel(new QLabel(this))
    , m_runs(new QSpinBox(this))
    , m_monteCarlo(new QPushButton(this))
    , m_progress(new QProgressBar(this))
    , m_cancel(new QPushButton(this))
    , m_copyReport(new QPushButton(this))
    , m_chart(new MonteCarloChart(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(4);

    const QStyle *style = QApplication::style();
    const auto setUp = [&](QAction *a, QStyle::StandardPixmap icon, const QKeySequence &key) {
        a->setIcon(style->standardIcon(icon));
        a->setShortcut(key);
        // Only while the view has focus: F10 and friends mean other things elsewhere.
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        addAction(a);
    };
    setUp(m_runAction, QStyle::SP_MediaPlay, QKeySequence(Qt::Key_F9));
    setUp(m_stepAction, QStyle::SP_ArrowForward, QKeySequence(Qt::Key_F10));
    setUp(m_continueAction, QStyle::SP_MediaSeekForward, QKeySequence(Qt::Key_F8));
    setUp(m_endAction, QStyle::SP_MediaSkipForward, QKeySequence(Qt::CTRL | Qt::Key_F8));
    setUp(m_restartAction, QStyle::SP_MediaSkipBackward,
          QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_F9));
    m_exportAction->setIcon(style->standardIcon(QStyle::SP_DialogSaveButton));
    connect(m_runAction, &QAction::triggered, this, &SimulationView::run);
    connect(m_stepAction, &QAction::triggered, this, &SimulationView::step);
    connect(m_continueAction, &QAction::triggered, this, &SimulationView::continueRun);
    connect(m_endAction, &QAction::triggered, this, &SimulationView::runToEnd);
    connect(m_restartAction, &QAction::triggered, this, &SimulationView::restart);
    connect(m_exportAction, &QAction::triggered, this, &SimulationView::exportTraceAs);
    connect(m_copyAction, &QAction::triggered, this, &SimulationView::copyTrace);

    m_toolbar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    m_toolbar->setIconSize(QSize(16, 16));
    m_toolbar->addAction(m_runAction);
    m_toolbar->addSeparator();
    m_toolbar->addAction(m_stepAction);
    m_toolbar->addAction(m_continueAction);
    m_toolbar->addAction(m_endAction);
    m_toolbar->addAction(m_restartAction);
    m_toolbar->addSeparator();
    m_toolbar->addAction(m_exportAction);
    m_toolbar->addAction(m_copyAction);
    layout->addWidget(m_toolbar);

    // The run's options: the seed decides the world drawn and the events.
    auto *options = new QHBoxLayout;
    options->setSpacing(6);
    m_seed->setRange(0, std::numeric_limits<int>::max());
    m_seed->setValue(1);
    m_maxReplans->setRange(0, 100);
    m_maxReplans->setValue(5);
    m_scriptsFirst->setChecked(true);
    m_seedLabel->setBuddy(m_seed);
    m_maxReplansLabel->setBuddy(m_maxReplans);
    options->addWidget(m_seedLabel);
    options->addWidget(m_seed);
    options->addSpacing(8);
    options->addWidget(m_maxReplansLabel);
    options->addWidget(m_maxReplans);
    options->addSpacing(8);
    options->addWidget(m_scriptsFirst);
    options->addStretch(1);
    layout->addLayout(options);
    // On a line of its own, wrapped: a long status must not widen the view.
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_status);

    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_message->hide();
    layout->addWidget(m_message);

    // --- the Run tab: the timeline over the trace and the state ---
    auto *runPage = new QWidget(this);
    auto *runLayout = new QVBoxLayout(runPage);
    runLayout->setContentsMargins(0, 4, 0, 0);
    m_timelineArea->setWidget(m_timeline);
    m_timelineArea->setWidgetResizable(true);
    m_timelineArea->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    m_timelineArea->setFrameShape(QFrame::StyledPanel);
    runLayout->addWidget(m_timelineArea);
    connect(m_timeline, &SimTimeline::entryClicked, this, &SimulationView::setCursor);

    auto *split = new QSplitter(Qt::Horizontal, runPage);
    m_traceView->setModel(m_trace);
    m_traceView->setRootIsDecorated(false);
    m_traceView->setUniformRowHeights(true);
    m_traceView->setSelectionMode(QAbstractItemView::SingleSelection);
    m_traceView->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_traceView->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_traceView->setTextElideMode(Qt::ElideRight);
    const int em = fontMetrics().horizontalAdvance(QLatin1Char('m'));
    m_traceView->header()->resizeSection(sim::TraceModel::PlaceColumn, 15 * em);
    connect(m_traceView->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex &current) {
                if (!m_settingCursor && current.isValid())
                    setCursor(current.row());
            });
    split->addWidget(m_traceView);

    auto *statePane = new QWidget(split);
    auto *stateLayout = new QVBoxLayout(statePane);
    stateLayout->setContentsMargins(0, 0, 0, 0);
    stateLayout->setSpacing(4);
    auto *stateBar = new QHBoxLayout;
    m_stateFilterEdit->setClearButtonEnabled(true);
    m_differences->setObjectName(QStringLiteral("differences"));
    stateBar->addWidget(m_stateFilterEdit, 1);
    stateBar->addWidget(m_differences);
    stateLayout->addLayout(stateBar);
    m_stateFilter->setSourceModel(m_state);
    m_stateFilter->setSortCaseSensitivity(Qt::CaseInsensitive);
    m_stateFilter->setSortLocaleAware(true);
    m_stateView->setModel(m_stateFilter);
    m_stateView->setRootIsDecorated(false);
    m_stateView->setUniformRowHeights(true);
    m_stateView->setAlternatingRowColors(true);
    m_stateView->setEditTriggers(QAbstractItemView::NoEditTriggers);
    // A fact's terms tell it from its neighbours: cut the predicate's middle first.
    m_stateView->setTextElideMode(Qt::ElideMiddle);
    // Unsorted by default: the model puts what changed now first. A click on
    // a header sorts; a third click goes back.
    m_stateView->setSortingEnabled(true);
    m_stateView->header()->setSortIndicatorClearable(true);
    m_stateView->header()->setSortIndicator(-1, Qt::AscendingOrder);
    QHeaderView *stateHeader = m_stateView->header();
    stateHeader->setStretchLastSection(false);
    stateHeader->setSectionResizeMode(sim::StateModel::FactColumn, QHeaderView::Stretch);
    stateHeader->resizeSection(sim::StateModel::WorldColumn, 5 * em);
    stateHeader->resizeSection(sim::StateModel::MonitorColumn, 8 * em);
    stateLayout->addWidget(m_stateView, 1);
    connect(m_stateFilterEdit, &QLineEdit::textChanged, this,
            [this](const QString &text) { m_stateFilter->setText(text.trimmed()); });
    connect(m_differences, &QCheckBox::toggled, m_stateFilter,
            &sim::StateFilter::setDifferencesOnly);
    split->addWidget(statePane);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 1);
    runLayout->addWidget(split, 1);
    m_tabs->addTab(runPage, QString());

    // --- the Monte Carlo tab ---
    auto *mcPage = new QWidget(this);
    auto *mcLayout = new QVBoxLayout(mcPage);
    mcLayout->setContentsMargins(0, 4, 0, 0);
    auto *mcBar = new QHBoxLayout;
    m_runs->setRange(1, MaxRuns);
    m_runs->setValue(100);
    m_runsLabel->setBuddy(m_runs);
    m_monteCarlo->setIcon(style->standardIcon(QStyle::SP_MediaPlay));
    m_progress->setRange(0, 100);
    m_progress->setFixedWidth(em * 16);
    mcBar->addWidget(m_runsLabel);
    mcBar->addWidget(m_runs);
    mcBar->addWidget(m_monteCarlo);
    mcBar->addWidget(m_progress);
    mcBar->addWidget(m_cancel);
    mcBar->addStretch(1);
    mcBar->addWidget(m_copyReport);
    mcLayout->addLayout(mcBar);
    auto *chartArea = new QScrollArea(mcPage);
    chartArea->setWidget(m_chart);
    chartArea->setWidgetResizable(true);
    chartArea->setFrameShape(QFrame::StyledPanel);
    mcLayout->addWidget(chartArea, 1);
    connect(m_monteCarlo, &QPushButton::clicked, this, &SimulationView::startMonteCarlo);
    connect(m_cancel, &QPushButton::clicked, this, &SimulationView::cancelMonteCarlo);
    connect(m_copyReport, &QPushButton::clicked, this, &SimulationView::copyReport);
    m_tabs->addTab(mcPage, QString());
    layout->addWidget(m_tabs, 1);

    retranslate();
    resizeTimeline();
    updateActions();
    updateStatus();
}

SimulationView::~SimulationView()
{
    cancelAll(true);
}

void SimulationView::setRequest(const QString &databasePath,
                                const QList<Id> &context,
                                const QList<reason::Fact> &goals)
{
    if (databasePath == m_request.databasePath && context == m_request.context &&
        goals == m_request.goals)
        return;
    cancelAll(false);
    m_request.databasePath = databasePath;
    m_request.context = context;
    m_request.goals = goals;
    dropShown();
}

void SimulationView::clear()
{
    cancelAll(true);
    m_request = {};
    dropShown();
}

void SimulationView::dropShown()
{
    m_run.reset();
    m_cursor = -1;
    m_trace->setRun(nullptr);
    m_timeline->setRun(nullptr);
    m_state->clear();
    m_chart->setStats(std::nullopt);
    m_message->hide();
    resizeTimeline();
    updateActions();
    updateStatus();
}

void SimulationView::setNotationLanguage(notation::Language language)
{
    m_language = language;
}

sim::Request SimulationView::request() const
{
    sim::Request r = m_request;
    r.maxReplans = m_maxReplans->value();
    r.scriptsFirst = m_scriptsFirst->isChecked();
    r.language = m_language;
    return r;
}

// --- the cursor ---

void SimulationView::setCursor(int entry)
{
    if (!m_run)
        return;
    entry = std::clamp(entry, -1, int(m_run->entries.size()) - 1);
    if (entry == m_cursor)
        return;
    m_cursor = entry;
    m_trace->setCursor(entry);
    m_timeline->setCursor(entry);
    m_state->show(m_run, entry);
    {
        m_settingCursor = true;
        const QModelIndex row = m_trace->index(std::max(entry, 0), 0);
        if (entry >= 0) {
            m_traceView->selectionModel()->setCurrentIndex(
                row, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
            m_traceView->scrollTo(row);
        } else {
            m_traceView->selectionModel()->clear();
        }
        m_settingCursor = false;
    }
    // Keep the cursor in sight on a timeline wider than the view.
    const QPoint at = m_timeline->entryPoint(entry);
    if (!at.isNull())
        m_timelineArea->ensureVisible(at.x(), at.y(), 60, 0);
    updateActions();
    updateStatus();
}

void SimulationView::step()
{
    if (m_run && m_cursor + 1 < m_run->entries.size())
        setCursor(sim::momentEnd(*m_run, m_cursor + 1));
}

void SimulationView::continueRun()
{
    if (!m_run)
        return;
    for (int i = m_cursor + 1; i < m_run->entries.size(); ++i)
        if (stopsContinue(m_run->entries[i].kind))
            return setCursor(i);
    runToEnd();
}

void SimulationView::runToEnd()
{
    if (m_run)
        setCursor(int(m_run->entries.size()) - 1);
}

void SimulationView::restart()
{
    if (m_run)
        setCursor(m_run->entries.isEmpty() ? -1 : sim::momentEnd(*m_run, 0));
}

// --- export ---

Status SimulationView::exportTrace(const QString &path) const
{
    if (!m_run)
        return Error{tr("There is no run to export")};
    QSaveFile file(path);
    const QByteArray json = QJsonDocument(m_run->json).toJson();
    if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size() || !file.commit())
        return Error{
            tr("Could not write %1: %2").arg(QDir::toNativeSeparators(path), file.errorString())};
    return {};
}

void SimulationView::exportTraceAs()
{
    if (!m_run)
        return;
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export Trace"), QStringLiteral("trace-seed-%1.json").arg(m_run->seed),
        tr("JSON files (*.json);;All files (*)"));
    if (path.isEmpty())
        return;
    if (const Status s = exportTrace(path); !s)
        showMessage(s.error(), true);
}

void SimulationView::copyTrace()
{
    if (m_run)
        QGuiApplication::clipboard()->setText(m_run->text);
}

void SimulationView::copyReport()
{
    if (m_chart->stats())
        QGuiApplication::clipboard()->setText(m_chart->stats()->text);
}

// --- state of the widgets ---

void SimulationView::updateActions()
{
    const bool request = hasRequest();
    const bool shown = m_run && !m_run->entries.isEmpty();
    const bool atEnd = !shown || m_cursor >= int(m_run->entries.size()) - 1;
    m_runAction->setEnabled(request);
    m_stepAction->setEnabled(shown && !atEnd);
    m_continueAction->setEnabled(shown && !atEnd);
    m_endAction->setEnabled(shown && !atEnd);
    m_restartAction->setEnabled(shown);
    m_exportAction->setEnabled(m_run != nullptr);
    m_copyAction->setEnabled(m_run != nullptr);
    const bool mc = m_monteCarloJob != 0;
    m_monteCarlo->setEnabled(request && !mc);
    m_progress->setVisible(mc);
    m_cancel->setVisible(mc);
    m_copyReport->setEnabled(m_chart->stats().has_value());
}

void SimulationView::updateStatus()
{
    if (!hasRequest()) {
        m_status->setText(tr("Choose a goal to simulate."));
        return;
    }
    if (m_runJob != 0) {
        m_status->setText(tr("Simulating…"));
        return;
    }
    if (!m_run) {
        m_status->setText(tr("Run simulates the plan from the seed; then step through it."));
        return;
    }
    const int n = int(m_run->entries.size());
    QString where = m_cursor >= 0 ? m_run->entries[m_cursor].place : tr("start");
    QString text =
        tr("Seed %1 · %2 (%3 of %4)").arg(m_run->seed).arg(where).arg(m_cursor + 1).arg(n);
    if (m_cursor >= n - 1)
        text += QStringLiteral(" · ") + m_run->endText;
    m_status->setText(text);
    m_status->setToolTip(m_run->task);
}

void SimulationView::showMessage(const QString &text, bool error)
{
    form::showMessage(m_message, text, error);
}

void SimulationView::resizeTimeline()
{
    // As tall as its lanes, never a vertical scroll bar; a horizontal one when long.
    const int bar = m_timelineArea->horizontalScrollBar()->sizeHint().height();
    m_timelineArea->setFixedHeight(m_timeline->sizeHint().height() + bar +
                                   2 * m_timelineArea->frameWidth());
}

void SimulationView::retranslate()
{
    const auto texts = [](QAction *a, const QString &text, const QString &tip) {
        a->setText(text);
        const QString key = a->shortcut().toString(QKeySequence::NativeText);
        a->setToolTip(key.isEmpty() ? tip : tr("%1 (%2)").arg(tip, key));
    };
    texts(m_runAction, tr("Run"),
          tr("Simulate the whole run from the seed, then show it from its start"));
    texts(m_stepAction, tr("Step"), tr("Show the next moment of the run"));
    texts(m_continueAction, tr("Continue"),
          tr("Go on to the next event, reflex, fault, failure, replan or the end"));
    texts(m_endAction, tr("Run to End"), tr("Show the whole run"));
    texts(m_restartAction, tr("Restart"), tr("Back to the start of the run"));
    texts(m_exportAction, tr("Export Trace…"), tr("Save the run's trace as JSON"));
    texts(m_copyAction, tr("Copy Trace"), tr("Copy the run's trace as text"));
    m_seedLabel->setText(tr("&Seed:"));
    m_seed->setToolTip(tr("The seed decides which assumptions hold and which events fire: the "
                          "same seed gives the same run"));
    m_maxReplansLabel->setText(tr("Max &replans:"));
    m_maxReplans->setToolTip(tr("How often the Monitor may replan before it gives up"));
    m_scriptsFirst->setText(tr("Scripts &first"));
    m_scriptsFirst->setToolTip(
        tr("Look for a Script of the model whose steps reach the goal before asking the planner"));
    m_stateFilterEdit->setPlaceholderText(tr("Filter facts"));
    m_differences->setText(tr("Only changes and doubts"));
    m_differences->setToolTip(tr("Show only the facts changed at this moment and those the "
                                 "Monitor is unsure or wrong about"));
    m_tabs->setTabText(0, tr("Run"));
    m_tabs->setTabText(1, tr("Monte Carlo"));
    m_runsLabel->setText(tr("R&uns:"));
    m_runs->setToolTip(tr("How many runs, with the seeds from the seed on"));
    m_monteCarlo->setText(tr("Run Monte Carlo"));
    m_monteCarlo->setToolTip(tr("Simulate the plan from many seeds: how often it reaches the "
                                "goal, and which facts make it fail"));
    m_progress->setFormat(tr("Simulating… %p%"));
    m_cancel->setText(tr("Cancel"));
    m_copyReport->setText(tr("Copy Report"));
    m_copyReport->setToolTip(tr("Copy the Monte Carlo's report as text"));
    m_trace->refreshHeaders();
    m_state->refreshHeaders();
    updateStatus();
}

void SimulationView::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        // The trace's texts were printed by the worker in the language of then:
        // the same seed prints the same run in the new one.
        if (m_run && m_runJob == 0)
            launchRun(m_runRequest, m_run->seed, m_cursor);
    }
    QWidget::changeEvent(event);
}

} // namespace sema::ui
