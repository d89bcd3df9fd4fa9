#include "robotexport.h"

#include "model/model.h"
#include "model/rows.h"
#include "model/sqlutil.h"
#include "store/database.h"
#include "store/writer.h"
#include "util/text.h"

#include <QDir>
#include <QFileInfo>
#include <QSaveFile>
#include <QUuid>

#include <cstdio>

namespace sema {

namespace {} // namespace

Status writeFile(const QString &path, const QByteArray &bytes)
{
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return Error{QStringLiteral("%1: %2").arg(path, f.errorString())};
    f.write(bytes);
    if (!f.commit())
        return Error{QStringLiteral("%1: %2").arg(path, f.errorString())};
    return {};
}

Status writeTextFile(const QString &path, const QString &text)
{
    return writeFile(path, text.toUtf8());
}

Result<RobotExportReport>
exportRobotDatabase(const Model &model, const QString &target, const QString &user)
{
    const QFileInfo out(target), in(model.database().path());
    if (out.exists() && out.canonicalFilePath() == in.canonicalFilePath())
        return Error{
            QStringLiteral("%1: is the model being exported; choose another file").arg(target)};
    if (out.exists()) {
        // Replacing an old export is expected; replacing anything else is not.
        QFile existing(out.absoluteFilePath());
        const QByteArray header =
            existing.open(QIODevice::ReadOnly) ? existing.read(16) : QByteArray();
        if (!header.isEmpty() && header != QByteArray("SQLite format 3\0", 16))
            return Error{QStringLiteral("%1: exists and is not an SQLite database; not overwritten")
                             .arg(target)};
    }
    if (!out.absoluteDir().exists())
        return Error{QStringLiteral("%1: no such directory").arg(out.absolutePath())};
    const QString temp = out.absoluteFilePath() + QStringLiteral(".tmp-") +
                         QUuid::createUuid().toString(QUuid::Id128).left(12);
    RobotExportReport report;
    Status status = [&]() -> Status {
        auto created = Database::create(temp, user, Database::Seed::ServiceRowsOnly,
                                        Database::Journal::Rollback);
        if (!created)
            return Error{created.error()};
        Database &db = *created.value();
        Model target(db, user);
        // Types the source defines beyond the paper's five travel with it.
        for (auto [id, name] : model.predicateTypes().asKeyValueRange()) {
            QSqlQuery q =
                runQuery(db, L("INSERT OR IGNORE INTO PredicateTypes VALUES (?, ?)"), {id, name});
            if (q.lastError().isValid())
                return Error{QStringLiteral("%1: %2").arg(temp, q.lastError().text())};
        }
        Result<Edit> e = target.edit(
            QString(),
            [&](Writer &w) -> Result<Id> {
                QSet<Id> liveTerms, livePredicates, liveProps, liveGroups, classification;
                for (const Term &t : model.terms()) {
                    if (Status s = rows::insertTerm(w, t); !s)
                        return Error{s.error()};
                    liveTerms.insert(t.id);
                    ++report.terms;
                }
                for (const Predicate &p : model.predicates()) {
                    if (Status s = rows::insertPredicate(w, p); !s)
                        return Error{s.error()};
                    livePredicates.insert(p.id);
                    if (p.typeId == int(PredicateType::Classification))
                        classification.insert(p.id);
                    ++report.predicates;
                }
                QSet<Id> children;
                for (const Prop &p : model.props()) {
                    bool live = livePredicates.contains(p.predicateId);
                    for (Id t : p.terms)
                        live = live && liveTerms.contains(t);
                    if (!live)
                        continue;
                    if (Status s = rows::insertProp(w, p); !s)
                        return Error{s.error()};
                    report.propRows += p.terms.size();
                    liveProps.insert(p.id);
                    if (classification.contains(p.predicateId) && p.terms.size() == 2)
                        children.insert(p.terms[0]);
                }
                for (const Group &g : model.groups()) {
                    if (Status s = rows::insertGroup(
                            w, {g.id, g.name.isEmpty() ? QString::number(g.id) : g.name, g.desc,
                                false});
                        !s)
                        return Error{s.error()};
                    liveGroups.insert(g.id);
                }
                for (const Membership &m : model.memberships()) {
                    if (!liveGroups.contains(m.groupId) || !liveProps.contains(m.propId))
                        continue;
                    if (Status s = w.insertRow(L("PropGroups"), {m.groupId, m.propId, m.validity});
                        !s)
                        return Error{s.error()};
                    ++report.memberships;
                }
                for (const Rule &r : model.rules()) {
                    if (Status s = rows::insertRule(w, r); !s)
                        return Error{s.error()};
                    ++report.rules;
                }
                for (const Script &sc : model.scripts()) {
                    if (Status s = rows::insertScript(w, sc); !s)
                        return Error{s.error()};
                    ++report.scripts;
                }
                for (const Task &t : model.tasks()) {
                    if (Status s = rows::insertTask(w, t); !s)
                        return Error{s.error()};
                    ++report.tasks;
                }
                // The robot reads TermTypes: recompute it rather than trust the source's.
                if (Status s = target.closureRebuild(w, children); !s)
                    return Error{s.error()};
                return Id(0);
            },
            false);
        if (!e)
            return Error{e.error()};
        report.termTypes = target.stats().termTypes;
        return {};
    }();
    if (!status) {
        QFile::remove(temp);
        QFile::remove(temp + QStringLiteral("-journal"));
        return Error{status.error()};
    }
    // rename(2) replaces the target atomically; QFile::rename would refuse an existing file.
    if (std::rename(QFile::encodeName(temp).constData(),
                    QFile::encodeName(out.absoluteFilePath()).constData()) != 0) {
        QFile::remove(temp);
        return Error{QStringLiteral("%1: cannot write: %2")
                         .arg(target, QString::fromLocal8Bit(strerror(errno)))};
    }
    return report;
}

} // namespace sema
