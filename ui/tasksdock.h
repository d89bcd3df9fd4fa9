#pragma once

#include "model/types.h"
#include "workerthreads.h"

#include <QHash>
#include <QString>
#include <QStringList>
#include <QTimer>
#include <QWidget>

class QAction;
class QCheckBox;
class QEvent;
class QLabel;
class QModelIndex;
class QProgressBar;
class QStandardItem;
class QStandardItemModel;
class QToolButton;
class QTreeView;

namespace sema::ui {

class Document;

// The Tasks dock: the model's Tasks, its regression tests, run again in the
// background after every edit, each shown passing or failing with the reason
// (monitor::runTask and describe(), as `sema-cli test` prints them), so that
// an edit that breaks a plan is seen at once.
//
// A run reads the file on a worker thread through its own read-only
// connection (WorkerThreads) and posts each task's result as it comes. An edit
// cancels the run it makes stale; the results shown stay, greyed, until the
// next run (started once the edits pause) replaces them.
class TasksWidget final : public QWidget
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(TasksWidget)

public:
    enum Column { TaskColumn, ResultColumn, TimeColumn, ColumnCount };
    enum Role {
        TaskIdRole = Qt::UserRole + 1, // on the task column: the Task's id
        StateRole,                     // int(State): the last result
        RunningRole,                   // bool: the run in progress is at this task
        StaleRole,                     // bool: the result is from before an edit
    };
    enum class State { NotRun, Passed, Failed };

    // How long the edits must pause before the tasks run again.
    static constexpr int DebounceMs = 300;

    explicit TasksWidget(QWidget *parent = nullptr);
    // Cancels a run and waits for its thread: none outlives the widget.
    ~TasksWidget() override;

    // Follows this document: runs its tasks now (if runs are automatic) and
    // after each of its edits, undos and redos. Null: cancels and joins any
    // run and empties the list.
    void setDocument(Document *document);
    // Runs every task now, cancelling a run in progress (Run Tasks).
    void runNow();

    // Whether an edit starts a run; remembered in QSettings.
    bool runsAutomatically() const;
    void setRunsAutomatically(bool on);

    bool isRunning() const { return m_current != 0; }
    // Worker threads not yet joined: a cancelled run is joined when it stops.
    int workerCount() const { return m_workers.count(); }
    // Runs cancelled before they ended, because an edit or a new run made them stale.
    int cancelledRuns() const { return m_cancelledRuns; }
    int passedCount() const { return m_counts[0]; }
    int failedCount() const { return m_counts[1]; }

    QAction *runAction() const { return m_runAction; }
    QCheckBox *autoRunBox() const { return m_autoRun; }
    QTreeView *view() const { return m_view; }
    QStandardItemModel *model() const { return m_model; }
    QLabel *summaryLabel() const { return m_summary; }
    QProgressBar *progressBar() const { return m_progress; }
    // Some result is from before an edit, or some task has none.
    bool isOutOfDate() const;
    // The row of a task; -1 when it is not listed.
    int rowOf(Id task) const;

Q_SIGNALS:
    // Double-click or Enter on a row.
    void taskActivated(sema::Id task);
    void countsChanged(int passed, int failed);
    // A run began (its worker is started) or ended: ok is false when it could
    // not read the model; a cancelled run does not end, it is dropped.
    void runStarted();
    void runFinished(bool ok);

protected:
    void changeEvent(QEvent *event) override;

private:
    struct Listed
    {
        Id id = 0;
        QString name;
    };
    struct Outcome
    {
        Id task = 0;
        bool passed = false;
        QString line;        // describe()
        QStringList reasons; // why it failed
        qint64 milliseconds = 0;
    };

    void onEdited();
    void launch();
    void onListed(quint64 id, const QList<Listed> &tasks);
    void onStarted(quint64 id, Id task, int done, int total);
    void syncRows(const QList<Listed> &tasks);
    void onResult(quint64 id, const Outcome &outcome);
    void onFinished(quint64 id, const QString &error);
    void cancelRun();
    void markStale();
    void setRow(int row, const Listed &task);
    void showState(int row);
    void updateSummary();
    static QString timeText(qint64 ms);
    void retranslate();
    void activate(const QModelIndex &index);

    QAction *m_runAction;
    QToolButton *m_runButton;
    QCheckBox *m_autoRun;
    QLabel *m_summary;
    QProgressBar *m_progress;
    QTreeView *m_view;
    QStandardItemModel *m_model;
    QTimer m_debounce;

    Document *m_document = nullptr;
    QString m_path;
    QString m_error; // why the last run could not read the model
    WorkerThreads m_workers;
    quint64 m_current = 0;            // the run whose results are shown as they come; 0: none
    QHash<Id, qint64> m_milliseconds; // each task's last time: the quick ones run first
    int m_cancelledRuns = 0;
    int m_counts[2] = {0, 0};
};

} // namespace sema::ui
