#pragma once

#include "util/result.h"

#include <QString>

namespace sema {

class Model;

struct RobotExportReport
{
    qint64 terms = 0, termTypes = 0, predicates = 0, propRows = 0, memberships = 0, rules = 0,
           scripts = 0, tasks = 0;
};

// Writes the database the robot reads: the paper's schema with Sema's
// extensions, live rows only (IDs kept, since the robot refers by ID),
// TermTypes recomputed from the classification. Written to a temporary file
// next to the target and renamed over it, so a reader never sees half a file.
Result<RobotExportReport>
exportRobotDatabase(const Model &model, const QString &target, const QString &user);

// Writes atomically (QSaveFile): the old file stays until the new one is complete.
Status writeFile(const QString &path, const QByteArray &bytes);
Status writeTextFile(const QString &path, const QString &text); // UTF-8

} // namespace sema
