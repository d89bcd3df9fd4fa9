#pragma once

#include "check/diagnostic.h"
#include "planjob.h"
#include "util/result.h"
#include "workerthreads.h"

#include <QMainWindow>

#include <atomic>
#include <memory>
#include <optional>
#include <vector>

class QAction;
class QCheckBox;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QProgressBar;
class QTabWidget;

namespace sema::ui {

class Document;
class PlanSetup;
class SimulationView;
class StateExplorer;
class WhyNotView;
class SvgGraphView;

// The plan debugger: what the robot plans for a goal in a context and why.
// The goal and context (or a saved Task) on the left; Plan (F5) runs the
// planner on a worker thread, with progress by planning level and Cancel
// (Esc); the tabs show the plan in the paper's notation, the plan's graph
// (causal links, control facts and their threats), the planning graph, and
// a state explorer. A click on a graph's node opens that element in the
// editor. The plan can be saved as a Script and the goal as a Task, each one
// undoable edit.
class PlanDebugger final : public QMainWindow
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(PlanDebugger)

public:
    explicit PlanDebugger(QWidget *parent = nullptr);
    ~PlanDebugger() override;

    void setDocument(Document *document);
    // After an edit: the choices are read again; with planningInputs (an edit
    // of anything but Scripts and Tasks) the plan shown is marked out of date.
    void modelChanged(bool planningInputs = true);

    enum Tab { PlanTab, PlanGraphTab, PlanningGraphTab, WhyNotTab, StateTab, SimulationTab };

    // Plans for the setup's goal; the result arrives with planFinished.
    void plan();
    void cancel();
    bool isPlanning() const { return m_current != 0; }
    // A task's context and goal, then plans.
    void planTask(Id task);
    const std::optional<PlanReport> &report() const { return m_report; }

    // The plan as a new Script named name (empty: the plan's own name), one edit.
    Status saveAsScript(const QString &name = {});
    // The setup as a new Task named name: a goal that no prop states creates it.
    Status saveAsTask(const QString &name);
    void copyPlan() const;
    // What a right-click on a node of the plan graph (planning: the planning
    // graph) offers: open its element, each of its terms, and for a step or an
    // action "Why not?" on its binding. Null for no node.
    QMenu *nodeMenu(const QString &nodeId, bool planning, QWidget *parent);

    PlanSetup *setup() const { return m_setup; }
    QTabWidget *tabs() const { return m_tabs; }
    QPlainTextEdit *planText() const { return m_text; }
    QLabel *statusLabel() const { return m_status; }
    QProgressBar *progressBar() const { return m_progress; }
    SvgGraphView *planGraphView() const { return m_planGraph; }
    SvgGraphView *planningGraphView() const { return m_planningGraph; }
    QCheckBox *mutexBox() const { return m_mutexes; }
    StateExplorer *stateExplorer() const { return m_explorer; }
    WhyNotView *whyNot() const { return m_whyNot; }
    SimulationView *simulation() const { return m_simulation; }
    QAction *planAction() const { return m_planAction; }
    QAction *cancelAction() const { return m_cancelAction; }
    QAction *saveScriptAction() const { return m_saveScript; }
    QAction *saveTaskAction() const { return m_saveTask; }

Q_SIGNALS:
    // A node, a step or a fact was activated: the editor shows that element.
    void openRequested(const sema::check::ElementRef &element);
    void planFinished(bool found);

protected:
    void changeEvent(QEvent *event) override;
    void closeEvent(QCloseEvent *event) override;
    void showEvent(QShowEvent *event) override;

private:
    void createActions();
    void saveLayout() const;
    void onProgress(quint64 id, const QString &stage, int level);
    void onFinished(quint64 id, PlanReport report);
    void showReport();
    void showPlanningGraph();
    void showGraph(SvgGraphView *view, const DrawnGraph &graph);
    void openNode(const DrawnGraph &graph, const QString &nodeId);
    void exportGraph(bool png);
    void updateActions();
    void retranslate();
    PlanRequest request() const;
    void setupChanged();

    Document *m_document = nullptr;
    PlanSetup *m_setup;
    QTabWidget *m_tabs;
    QLabel *m_status;
    QLabel *m_warnings;
    QPlainTextEdit *m_text;
    SvgGraphView *m_planGraph;
    SvgGraphView *m_planningGraph;
    QCheckBox *m_mutexes;
    QLabel *m_planningInfo;
    StateExplorer *m_explorer;
    WhyNotView *m_whyNot;
    SimulationView *m_simulation;
    QProgressBar *m_progress;
    QAction *m_planAction, *m_cancelAction, *m_saveScript, *m_saveTask, *m_copyPlan;
    QAction *m_exportSvg, *m_exportPng;
    QString m_exportDir;
    std::optional<PlanReport> m_report;
    bool m_stale = false;         // the model changed since the plan shown was made
    bool m_refreshOnShow = false; // … while the window was hidden
    bool m_changedWhilePlanning = false;
    PlanRequest m_planned;       // what the run in progress plans for
    PlanRequest m_reportRequest; // what the report shown was planned for
    quint64 m_current = 0;       // the planning run whose result is wanted
    WorkerThreads m_workers;     // last: its destructor joins them before the rest goes
};

} // namespace sema::ui
