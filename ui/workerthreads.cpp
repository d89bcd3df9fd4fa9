#include "workerthreads.h"

#include <QThread>

#include <algorithm>

namespace sema::ui {

WorkerThreads::~WorkerThreads()
{
    cancelAll(true);
}

quint64 WorkerThreads::start(const QString &name, Body body)
{
    const quint64 id = ++m_nextId;
    auto cancel = std::make_shared<std::atomic_bool>(false);
    QThread *thread = QThread::create([id, cancel, body = std::move(body)] { body(id, *cancel); });
    thread->setObjectName(name + QStringLiteral("-%1").arg(id));
    m_workers.push_back({id, thread, cancel});
    thread->start(QThread::LowPriority);
    return id;
}

void WorkerThreads::reap(quint64 id)
{
    const auto it = std::find_if(m_workers.begin(), m_workers.end(),
                                 [id](const Worker &w) { return w.id == id; });
    if (it == m_workers.end()) // already joined by cancelAll(true)
        return;
    it->thread->wait();
    delete it->thread;
    m_workers.erase(it);
}

void WorkerThreads::cancel(quint64 id)
{
    for (const Worker &w : m_workers)
        if (w.id == id)
            w.cancel->store(true);
}

int WorkerThreads::cancelAll(bool join)
{
    int cancelled = 0;
    for (const Worker &w : m_workers)
        cancelled += w.cancel->exchange(true) ? 0 : 1;
    if (join) {
        for (const Worker &w : m_workers) {
            w.thread->wait();
            delete w.thread;
        }
        m_workers.clear();
    }
    return cancelled;
}

} // namespace sema::ui
