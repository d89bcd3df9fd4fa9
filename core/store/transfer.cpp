#include "transfer.h"

#include "database.h"
#include "schema.h"

#include <QDir>
#include <QFileInfo>
#include <QScopeGuard>
#include <QUuid>

namespace sema {

namespace {

// Where the copy is made before it takes the target's place: beside a file, or
// a schema of its own on the same server.
Result<QString> stagingLocation(const QString &target)
{
    const QString tag = QUuid::createUuid().toString(QUuid::Id128).left(12);
    if (!isServerLocation(target))
        return QString(QFileInfo(target).absoluteFilePath() + QStringLiteral(".tmp-") + tag);
    Result<ServerLocation> where = parseServerLocation(target);
    if (!where)
        return Error{where.error()};
    ServerLocation staging = where.value();
    QString name = staging.model;
    while (name.toUtf8().size() > 63 - 1 - tag.size())
        name.chop(1);
    staging.model = name + QLatin1Char('~') + tag;
    return staging.display();
}

bool sameLocation(const QString &a, const QString &b)
{
    if (isServerLocation(a) || isServerLocation(b)) {
        Result<ServerLocation> x = parseServerLocation(a), y = parseServerLocation(b);
        return x && y && x->display() == y->display();
    }
    const QFileInfo fa(a), fb(b);
    return fa.exists() && fb.exists() && fa.canonicalFilePath() == fb.canonicalFilePath();
}

Result<CopyReport> copyRows(Database &from, Database &to)
{
    CopyReport report;
    // One moment of the source: a commit landing between two tables' reads
    // would otherwise be half in the copy (a term's TermTypes row without it).
    if (Status s = from.beginSnapshot(); !s)
        return Error{s.error()};
    const auto endSnapshot = qScopeGuard([&] { from.rollback(); });
    if (Status s = to.begin(); !s)
        return Error{s.error()};
    // The history travels with the model: a team's record survives push --force.
    for (const schema::Table &t : schema::tables() + schema::historyTables()) {
        if (!from.hasTable(t.name) || !to.hasTable(t.name))
            continue;
        Database::BulkInsert insert(to, t.name, t.columns);
        if (!insert.isValid()) {
            to.rollback();
            return Error{QStringLiteral("%1: cannot write %2").arg(to.path(), t.name)};
        }
        std::optional<Error> failed;
        QVariantList values(t.columns.size());
        const Status read = from.scanTable(t.name, [&](const RowView &row) {
            if (failed)
                return;
            for (int i = 0; i < t.columns.size(); ++i) {
                if (row.isNull(i))
                    values[i] = QVariant();
                else if (schema::isTextColumn(t.columns[i]))
                    values[i] = row.text(i);
                else
                    values[i] = row.integer(i);
            }
            if (Status s = insert.insert(values); !s)
                failed = Error{s.error()};
            ++report.rows;
        });
        if (!read || failed) {
            to.rollback();
            return Error{failed ? failed->message : read.error()};
        }
        ++report.tables;
    }
    if (Status s = to.commit(); !s)
        return Error{s.error()};
    return report;
}

} // namespace

Result<CopyReport>
copyModel(Database &from, const QString &target, const QString &user, bool replace)
{
    if (from.flavour() != Database::Flavour::Sema)
        return Error{QStringLiteral("%1: in the paper's schema or an older Sema's; open it for "
                                    "editing once (sema-cli load, or the editor) to upgrade it, "
                                    "then copy it")
                         .arg(from.path())};
    if (sameLocation(from.path(), target))
        return Error{
            QStringLiteral("%1: is the model being copied; choose another place").arg(target)};
    Result<bool> exists = Database::exists(target);
    if (!exists)
        return Error{exists.error()};
    if (exists.value() && !replace)
        return Error{QStringLiteral("%1: already exists; add --force to replace it").arg(target)};
    if (!isServerLocation(target) && !QFileInfo(target).absoluteDir().exists())
        return Error{QStringLiteral("%1: no such directory").arg(QFileInfo(target).absolutePath())};
    Result<QString> staging = stagingLocation(target);
    if (!staging)
        return Error{staging.error()};
    Result<CopyReport> copied = [&]() -> Result<CopyReport> {
        auto created = Database::create(staging.value(), user, Database::Seed::Nothing);
        if (!created)
            return Error{created.error()};
        return copyRows(from, *created.value());
    }();
    if (copied) {
        if (Status s = Database::replace(staging.value(), target); !s)
            copied = Error{s.error()};
    }
    if (!copied)
        Database::discard(staging.value());
    return copied;
}

} // namespace sema
