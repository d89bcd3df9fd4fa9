#pragma once

#include "notation/keywords.h"
#include "reason/facts.h"
#include "simulationdata.h"

#include <QList>
#include <QString>
#include <QWidget>

#include <atomic>
#include <memory>
#include <vector>

class QAction;
class QCheckBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QSpinBox;
class QTabWidget;
class QThread;
class QToolBar;
class QTreeView;

// The header, not a forward declaration of the template (see problemsdock.h).
#include "util/result.h"
#include "workerthreads.h"

namespace sema::ui {

class MonteCarloChart;
class SimTimeline;
namespace sim {
class StateFilter;
class StateModel;
class TraceModel;
} // namespace sim

// The plan debugger's Simulation view: the Monitor and the simulated agent on
// a goal in a context (docs/monitor.md). Run computes a whole run from the
// seed on a worker thread; the run is then shown from its start, and Step,
// Continue, Run to End and Restart move a cursor over its trace (a run is
// deterministic per seed, so they are instant). The trace list, the timeline
// and the state panel (the world at the cursor and the Monitor's beliefs)
// follow the cursor. Monte Carlo runs K seeds on a worker and charts the
// success rate and the facts that most often failed.
//
// Workers open their own read-only connection to the file, as the Problems
// dock's check does; what they send back is model-level (facts as predicate
// and terms) and printed there.
class SimulationView final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(SimulationView)

public:
    explicit SimulationView(QWidget *parent = nullptr);
    // Cancels what runs and waits for the threads: none outlives the widget.
    ~SimulationView() override;

    // The task to simulate. A different one drops the run and statistics shown.
    void setRequest(const QString &databasePath,
                    const QList<Id> &context,
                    const QList<reason::Fact> &goals);
    // The model was closed: cancels and joins the workers, shows nothing.
    void clear();
    void setNotationLanguage(notation::Language language);
    bool hasRequest() const { return !m_request.databasePath.isEmpty(); }

    // --- what the buttons do ---
    void run();
    void step();
    void continueRun(); // to the next failure, replan, event, reflex, fault or end
    void runToEnd();
    void restart();
    void startMonteCarlo();
    void cancelMonteCarlo();
    void setCursor(int entry); // -1: before the first entry
    // The trace as Report::json writes it, written whole or not at all.
    Status exportTrace(const QString &path) const;

    // --- for the plan panel and the tests ---
    bool isRunning() const { return m_runJob != 0; }
    bool isMonteCarloRunning() const { return m_monteCarloJob != 0; }
    int workerCount() const { return m_workers.count(); }
    const sim::Run *currentRun() const { return m_run.get(); }
    int cursor() const { return m_cursor; }
    QAction *runAction() const { return m_runAction; }
    QAction *stepAction() const { return m_stepAction; }
    QAction *continueAction() const { return m_continueAction; }
    QAction *runToEndAction() const { return m_endAction; }
    QAction *restartAction() const { return m_restartAction; }
    QAction *exportAction() const { return m_exportAction; }
    QAction *copyAction() const { return m_copyAction; }
    QSpinBox *seedSpin() const { return m_seed; }
    QSpinBox *maxReplansSpin() const { return m_maxReplans; }
    QCheckBox *scriptsFirstCheck() const { return m_scriptsFirst; }
    QSpinBox *runsSpin() const { return m_runs; }
    QPushButton *monteCarloButton() const { return m_monteCarlo; }
    QPushButton *cancelButton() const { return m_cancel; }
    QProgressBar *progressBar() const { return m_progress; }
    QTabWidget *tabs() const { return m_tabs; }
    QTreeView *traceView() const { return m_traceView; }
    sim::TraceModel *traceModel() const { return m_trace; }
    QTreeView *stateView() const { return m_stateView; }
    sim::StateModel *stateModel() const { return m_state; }
    SimTimeline *timeline() const { return m_timeline; }
    MonteCarloChart *chart() const { return m_chart; }
    QLabel *statusLabel() const { return m_status; }
    QLabel *messageLabel() const { return m_message; }

Q_SIGNALS:
    void runFinished(bool ok);
    void monteCarloFinished(bool ok);

protected:
    void changeEvent(QEvent *event) override;

private:
    sim::Request request() const;
    void dropShown(); // the run and statistics shown are for another task
    // keepCursor: where to put the cursor in the new run; FromStart: the run's start.
    static constexpr int FromStart = -2;
    void launchRun(const sim::Request &request, quint64 seed, int keepCursor);
    void onRunFinished(quint64 id, Result<sim::Run> &result, int keepCursor);
    void onMonteCarloProgress(quint64 id, int done, int runs);
    void onMonteCarloFinished(quint64 id, Result<sim::Stats> &result);
    void cancel(quint64 id);
    void cancelAll(bool join);
    void copyTrace();
    void copyReport();
    void exportTraceAs();
    void updateActions();
    void updateStatus();
    void showMessage(const QString &text, bool error);
    void resizeTimeline();
    void retranslate();

    sim::Request m_request;
    notation::Language m_language = notation::Language::Russian;
    std::shared_ptr<const sim::Run> m_run;
    sim::Request m_runRequest; // what m_run was computed from
    int m_cursor = -1;
    bool m_settingCursor = false;

    QToolBar *m_toolbar;
    QAction *m_runAction;
    QAction *m_stepAction;
    QAction *m_continueAction;
    QAction *m_endAction;
    QAction *m_restartAction;
    QAction *m_exportAction;
    QAction *m_copyAction;
    QLabel *m_seedLabel;
    QSpinBox *m_seed;
    QLabel *m_maxReplansLabel;
    QSpinBox *m_maxReplans;
    QCheckBox *m_scriptsFirst;
    QLabel *m_status;
    QLabel *m_message;
    QTabWidget *m_tabs;
    QScrollArea *m_timelineArea;
    SimTimeline *m_timeline;
    sim::TraceModel *m_trace;
    QTreeView *m_traceView;
    sim::StateModel *m_state;
    sim::StateFilter *m_stateFilter;
    QLineEdit *m_stateFilterEdit;
    QCheckBox *m_differences;
    QTreeView *m_stateView;
    QLabel *m_runsLabel;
    QSpinBox *m_runs;
    QPushButton *m_monteCarlo;
    QProgressBar *m_progress;
    QPushButton *m_cancel;
    QPushButton *m_copyReport;
    MonteCarloChart *m_chart;

    quint64 m_runJob = 0;        // the run whose result will be shown; 0: none
    quint64 m_monteCarloJob = 0; // the Monte Carlo whose result will be shown; 0: none
    WorkerThreads m_workers;     // last: its destructor joins them before the rest goes
};

} // namespace sema::ui
