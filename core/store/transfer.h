#pragma once

#include "util/result.h"

#include <QString>

namespace sema {

class Database;

struct CopyReport
{
    int tables = 0;
    qint64 rows = 0;
};

// Copies a whole model to another location, a file or a server (sema-cli push
// and pull): every row of every table as it is, deleted rows and the audit
// columns included, so the copy has the same history. All or nothing: the copy
// is made beside the target and put in its place in one step at the end. An
// existing target is replaced only when asked to.
Result<CopyReport>
copyModel(Database &from, const QString &target, const QString &user, bool replace);

} // namespace sema
