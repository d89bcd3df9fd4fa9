#pragma once

#include <QString>
#include <QStringList>

namespace sema::bench {

// The stages sema-bench runs in child processes (--stage NAME).
void stageLoad(const QString &dbPath,
               const QString &file,
               const QStringList &sql,
               const QStringList &sqlAfter);
void stageOpen(const QString &dbPath);
void stageDump(const QString &dbPath, const QString &target);
void stageExport(const QString &dbPath, const QString &target);
void stageEdit(const QString &dbPath, int edits, quint64 seed, const QStringList &sql);

} // namespace sema::bench
