#pragma once

#include <QString>
#include <QtGlobal>

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

class QThread;

namespace sema::ui {

// The worker threads of a dock that reads the whole model in the background
// (Problems, Tasks). Each run has an id, a thread of its own and a cancel flag
// it shares with its owner. A run opens its own read-only connection (QtSql
// connections belong to the thread that made them; the file is in WAL mode, so
// it reads while the GUI writes) and, as its last act, posts its plain result
// to the owner with Qt::QueuedConnection; the owner then reaps it. The
// destructor cancels and joins every run: none outlives its owner, and
// ~QObject drops what they had queued.
class WorkerThreads final
{
    Q_DISABLE_COPY_MOVE(WorkerThreads)

public:
    using Body = std::function<void(quint64 id, const std::atomic_bool &cancel)>;

    WorkerThreads() = default;
    ~WorkerThreads();

    // Runs body on a new low-priority thread named "<name>-<id>"; the id is never 0.
    quint64 start(const QString &name, Body body);
    // Joins a run that has posted its result (brief: that was its last act);
    // a run already joined is nothing.
    void reap(quint64 id);
    // Sets one run's cancel flag; it stops at its next check and is reaped
    // when its result arrives.
    void cancel(quint64 id);
    // Sets every run's cancel flag; with join, also waits for each and forgets
    // it. The cancelled runs that are not joined stop at their next check of the
    // flag and are reaped when their result arrives. Returns how many runs were
    // not cancelled before.
    int cancelAll(bool join);
    // Runs not yet joined: running, or finished with their result still queued.
    int count() const { return int(m_workers.size()); }

private:
    struct Worker
    {
        quint64 id = 0;
        QThread *thread = nullptr;
        std::shared_ptr<std::atomic_bool> cancel;
    };

    std::vector<Worker> m_workers;
    quint64 m_nextId = 0;
};

} // namespace sema::ui
