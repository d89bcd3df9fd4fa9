// The worker threads of the docks, as the process has them (Linux).
#pragma once

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QString>

namespace sematest {

// Threads of this process whose name starts with prefix: a dock names its
// workers (WorkerThreads: "sema-check-3"), so a test sees whether one outlives it.
inline int threadsNamed(const QByteArray &prefix)
{
    int n = 0;
    const QDir threads(QStringLiteral("/proc/self/task"));
    for (const QString &t : threads.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        QFile comm(threads.filePath(t + QStringLiteral("/comm")));
        if (comm.open(QIODevice::ReadOnly) && comm.readAll().startsWith(prefix))
            ++n;
    }
    return n;
}

} // namespace sematest
