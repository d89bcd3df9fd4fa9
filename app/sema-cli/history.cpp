// sema-cli history and revert: who changed what, and an old change undone as a new edit.
#include "model/history.h"

#include "cli.h"
#include "model/model.h"
#include "model/sqlutil.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

using namespace sema;

namespace sema::cli {

namespace {

QString kindName(history::Kind kind)
{
    switch (kind) {
    case history::Kind::Undo:
        return QStringLiteral("undo");
    case history::Kind::Redo:
        return QStringLiteral("redo");
    case history::Kind::Revert:
        return QStringLiteral("revert");
    case history::Kind::Edit:
        break;
    }
    return QStringLiteral("edit");
}

// --element KIND:NAME, the element whose history is asked for: a live one of
// that name, or else the latest deleted one (who deleted it is history too).
Result<history::ElementKey> elementOption(const Database &db, const QString &text)
{
    const qsizetype colon = text.indexOf(QLatin1Char(':'));
    const QString kind = text.left(colon).toLower();
    const QString name = text.mid(colon + 1);
    const std::pair<const char *, const char *> kinds[] = {
        {"term", "Terms"}, {"predicate", "Predicates"}, {"group", "Groups"},
        {"rule", "Rules"}, {"script", "Scripts"},       {"task", "Tasks"},
    };
    for (const auto &[word, table] : kinds) {
        if (colon < 0 || kind != QLatin1String(word))
            continue;
        QSqlQuery q = runQuery(db,
                               QStringLiteral("SELECT ID FROM %1 WHERE Name = ? ORDER BY Deleted, "
                                              "ID DESC")
                                   .arg(QLatin1String(table)),
                               {name});
        if (q.next())
            return history::ElementKey{QString::fromLatin1(table), q.value(0).toLongLong()};
        return Error{QStringLiteral("--element: no %1 named '%2'").arg(kind, name)};
    }
    return Error{QStringLiteral("--element takes KIND:NAME, KIND one of term, predicate, group, "
                                "rule, script, task (not '%1')")
                     .arg(text)};
}

} // namespace

int cmdHistory(const QStringList &args, const QCommandLineParser &p)
{
    if (args.size() != 1)
        return fail(Usage, QStringLiteral("history takes one argument: MODEL.db"));
    auto db = openForReading(args[0]);
    if (!db)
        return fail(Usage, db.error());
    if (!history::isKept(*db.value()))
        return fail(Usage, QStringLiteral("%1: keeps no change history (a database in the "
                                          "paper's schema, or an older Sema's model: open it "
                                          "for editing once to upgrade it)")
                               .arg(args[0]));
    Result<int> limit = intOption(p, QStringLiteral("limit"), 50, 1);
    if (!limit)
        return fail(Usage, limit.error());
    std::optional<history::ElementKey> element;
    if (p.isSet(QStringLiteral("element"))) {
        Result<history::ElementKey> key =
            elementOption(*db.value(), p.value(QStringLiteral("element")));
        if (!key)
            return fail(Usage, key.error());
        element = key.value();
    }
    Result<QList<history::Entry>> entries = history::entries(*db.value(), element, limit.value());
    if (!entries)
        return fail(Usage, entries.error());
    if (p.isSet(QStringLiteral("json"))) {
        QJsonArray list;
        for (const history::Entry &e : entries.value())
            list.append(QJsonObject{{QStringLiteral("id"), e.id},
                                    {QStringLiteral("kind"), kindName(e.kind)},
                                    {QStringLiteral("target"), e.target},
                                    {QStringLiteral("description"), e.description},
                                    {QStringLiteral("date"), e.date},
                                    {QStringLiteral("user"), e.user},
                                    {QStringLiteral("revertible"), e.revertible}});
        out() << QJsonDocument(list).toJson(QJsonDocument::Indented);
        return Ok;
    }
    if (entries->isEmpty())
        out() << args[0] << ": no changes recorded"
              << (element ? QStringLiteral(" of %1").arg(p.value(QStringLiteral("element")))
                          : QString())
              << (element ? " (bulk loads record no elements)" : "") << Qt::endl;
    for (const history::Entry &e : entries.value()) {
        QString what = e.description;
        if (e.kind != history::Kind::Edit)
            what = QStringLiteral("%1 of #%2: %3").arg(kindName(e.kind)).arg(e.target).arg(what);
        out() << '#' << e.id << '\t' << history::localDate(e.date) << '\t' << e.user << '\t' << what
              << (e.revertible ? "" : "  (bulk load: not revertible)") << '\n';
    }
    return Ok;
}

int cmdRevert(const QStringList &args)
{
    bool isNumber = false;
    const qint64 id = args.value(1).remove(QLatin1Char('#')).toLongLong(&isNumber);
    if (args.size() != 2 || !isNumber)
        return fail(Usage, QStringLiteral("revert takes two arguments: MODEL.db CHANGE (the "
                                          "number sema-cli history shows)"));
    auto db = Database::open(args[0], Database::Mode::ReadWrite);
    if (!db)
        return fail(Usage, db.error());
    Model model(*db.value(), userName());
    Result<Edit> edit = model.revertChange(id);
    if (!edit)
        return fail(InputErrors, edit.error());
    out() << args[0] << ": " << edit->description << " (change #" << edit->historyId << ", "
          << edit->changes.rows.size() << " rows)" << Qt::endl;
    return Ok;
}

} // namespace sema::cli
