#pragma once

// What every benchmark prints about where its numbers come from: the machine
// and the state of the sources measured.
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>

#include <cstdlib>
#include <sys/utsname.h>
#include <unistd.h>

namespace sema::bench {

inline QString machine()
{
    struct utsname u = {};
    uname(&u);
    QString cpu;
    QFile f(QStringLiteral("/proc/cpuinfo"));
    if (f.open(QIODevice::ReadOnly))
        for (const QByteArray &line : f.readAll().split('\n'))
            if (line.startsWith("model name")) {
                cpu = QString::fromUtf8(line.mid(line.indexOf(':') + 1).trimmed());
                break;
            }
    double load[3] = {0, 0, 0};
    getloadavg(load, 3);
    return QStringLiteral("%1 cores (%2), %3 %4, load average before the run %5")
        .arg(sysconf(_SC_NPROCESSORS_ONLN))
        .arg(cpu, QString::fromUtf8(u.sysname), QString::fromUtf8(u.release))
        .arg(load[0], 0, 'f', 2);
}

// The commit of SEMA_SOURCE_DIR, and whether the folders measured had local changes.
inline QString sourceState(const QStringList &folders)
{
    const QString dir = QStringLiteral(SEMA_SOURCE_DIR);
    auto git = [&](const QStringList &args) {
        QProcess p;
        p.start(QStringLiteral("git"), QStringList{QStringLiteral("-C"), dir} + args);
        if (!p.waitForFinished(10000) || p.exitCode() != 0)
            return QString();
        return QString::fromUtf8(p.readAllStandardOutput()).trimmed();
    };
    const QString commit =
        git({QStringLiteral("rev-parse"), QStringLiteral("--short"), QStringLiteral("HEAD")});
    if (commit.isEmpty())
        return QStringLiteral("%1 (not a git checkout)").arg(dir);
    const QString changed = git(
        QStringList{QStringLiteral("status"), QStringLiteral("--porcelain"), QStringLiteral("--")} +
        folders);
    QStringList named;
    for (const QString &f : folders)
        named << f + QLatin1Char('/');
    const QString where = named.join(QStringLiteral(" and "));
    const qsizetype n = changed.isEmpty() ? 0 : changed.split(QLatin1Char('\n')).size();
    return n == 0 ? QStringLiteral("%1 at commit %2, %3 unmodified").arg(dir, commit, where)
                  : QStringLiteral("%1 at commit %2 with %3 locally modified file(s) in %4")
                        .arg(dir, commit)
                        .arg(n)
                        .arg(where);
}

} // namespace sema::bench
