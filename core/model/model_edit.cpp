// Edits of predicates, props and groups.
#include "model.h"
#include "model/rows.h"
#include "model/sqlutil.h"
#include "model/validation.h"
#include "store/database.h"
#include "store/schema.h"
#include "store/writer.h"
#include "util/text.h"

namespace sema {

using validation::checkDesc;
using validation::checkPercent;

Result<Edit> Model::setDeleted(const QString &table, Id id, bool deleted, const QString &what)
{
    QSqlQuery q = runQuery(m_db, L("SELECT Name, Deleted FROM %1 WHERE ID = ?").arg(table), {id});
    if (!q.next() || (q.value(1).toInt() != 0) == deleted)
        return Error{deleted ? tr("no %1 with ID %2").arg(what).arg(id)
                             : tr("no deleted %1 with ID %2").arg(what).arg(id)};
    const QString name = q.value(0).toString();
    const QString text =
        deleted ? tr("Delete %1 %2").arg(what, name) : tr("Restore %1 %2").arg(what, name);
    return edit(text, [&](Writer &w) -> Result<Id> {
        if (!deleted) {
            QSqlQuery other = runQuery(
                m_db, L("SELECT ID FROM %1 WHERE Name = ? AND Deleted = 0").arg(table), {name});
            if (other.next())
                return Error{tr("a %1 named '%2' already exists (ID %3); rename it first")
                                 .arg(what, name, other.value(0).toString())};
        }
        if (Status s = w.update(table, {id}, {{L("Deleted"), deleted ? 1 : 0}}); !s)
            return Error{s.error()};
        return id;
    });
}

// ---------------------------------------------------------------- predicates

namespace {

Status checkPredicate(const Model &m, const Predicate &p)
{
    if (Status s = m.checkName(Model::tr("Predicate"), p.name); !s)
        return s;
    if (Status s = checkDesc(Model::tr("predicate"), p.name, p.desc); !s)
        return s;
    if (!m.predicateTypes().contains(p.typeId))
        return Error{Model::tr("predicate '%1' has unknown type %2 (expected one of the "
                               "PredicateTypes)")
                         .arg(p.name)
                         .arg(p.typeId)};
    if (p.slots.isEmpty())
        return Error{
            Model::tr("predicate '%1' has no slots (expected at least one term)").arg(p.name)};
    for (qsizetype i = 0; i < p.slots.size(); ++i) {
        std::optional<Term> t = m.term(p.slots[i]);
        if (!t || t->deleted)
            return Error{Model::tr("slot %1 of predicate '%2' names no term (ID %3)")
                             .arg(i + 1)
                             .arg(p.name)
                             .arg(p.slots[i])};
    }
    if (p.typeId == int(PredicateType::Classification) && p.slots.size() != 2)
        return Error{Model::tr("classification predicate '%1' has %2 slots (expected 2: subclass, "
                               "superclass)")
                         .arg(p.name)
                         .arg(p.slots.size())};
    if (std::optional<Id> other = m.predicateId(p.name); other && *other != p.id)
        return Error{
            Model::tr("a predicate named '%1' already exists (ID %2)").arg(p.name).arg(*other)};
    return {};
}

} // namespace

Result<Edit> Model::createPredicate(const Predicate &input)
{
    return edit(tr("Create predicate %1").arg(input.name), [&](Writer &w) -> Result<Id> {
        Predicate p = input;
        Result<Id> id = nextId(L("Predicates"));
        if (!id)
            return id;
        p.id = *id;
        if (Status s = checkPredicate(*this, p); !s)
            return Error{s.error()};
        if (Status s = rows::insertPredicate(w, p); !s)
            return Error{s.error()};
        return p.id;
    });
}

Result<Edit> Model::updatePredicate(const Predicate &p)
{
    std::optional<Predicate> old = predicate(p.id);
    if (!old || old->deleted)
        return Error{tr("no predicate with ID %1").arg(p.id)};
    return edit(tr("Change predicate %1").arg(old->name), [&](Writer &w) -> Result<Id> {
        if (Status s = checkPredicate(*this, p); !s)
            return Error{s.error()};
        if (p.slots != old->slots || p.typeId != old->typeId) {
            // Props must still fit the template after the change.
            QSqlQuery q = runQuery(m_db,
                                   L("SELECT ID FROM Props WHERE PredicateID = ? AND TermNo = 1 "
                                     "AND Deleted = 0"),
                                   {p.id});
            QList<Id> ids;
            while (q.next())
                ids << q.value(0).toLongLong();
            if (p.typeId != old->typeId &&
                (p.typeId == int(PredicateType::Classification) ||
                 old->typeId == int(PredicateType::Classification)) &&
                !ids.isEmpty())
                return Error{tr("predicate '%1' has %n props; its classification type cannot "
                                "change while it has props",
                                nullptr, int(ids.size()))
                                 .arg(old->name)};
            for (Id pid : std::as_const(ids)) {
                std::optional<Prop> pr = prop(pid);
                if (pr->terms.size() != p.slots.size())
                    return Error{tr("%1 has %2 terms; the predicate would have %3 slots")
                                     .arg(propText(pr->predicateId, pr->terms))
                                     .arg(pr->terms.size())
                                     .arg(p.slots.size())};
                if (p.typeId != int(PredicateType::Classification))
                    for (qsizetype i = 0; i < p.slots.size(); ++i)
                        if (!fits(pr->terms[i], p.slots[i]))
                            return Error{tr("%1: '%2' would not fit slot %3 (%4)")
                                             .arg(propText(pr->predicateId, pr->terms),
                                                  termName(pr->terms[i]))
                                             .arg(i + 1)
                                             .arg(termName(p.slots[i]))};
            }
        }
        if (Status s = w.update(L("Predicates"), {p.id}, rows::predicate(p)); !s)
            return Error{s.error()};
        if (p.slots != old->slots) {
            for (qsizetype i = 0; i < old->slots.size(); ++i)
                if (Status s = w.remove(L("PredicateTerms"), {p.id, int(i + 1)}); !s)
                    return Error{s.error()};
            if (Status s = rows::writePredicateSlots(w, p); !s)
                return Error{s.error()};
        }
        return p.id;
    });
}

Result<Edit> Model::deletePredicate(Id id)
{
    QSqlQuery used = runQuery(m_db,
                              L("SELECT DISTINCT r.Name FROM RuleStatements s JOIN Rules r ON "
                                "r.ID = s.RuleID AND r.Deleted = 0 WHERE s.PredicateID = ?"),
                              {id});
    if (used.next())
        return Error{tr("predicate %1 is used by rule %2; remove that use first")
                         .arg(predicate(id) ? predicate(id)->name : QString::number(id),
                              used.value(0).toString())};
    QSqlQuery props = runQuery(m_db,
                               L("SELECT 1 FROM Props WHERE PredicateID = ? AND TermNo = 1 AND "
                                 "Deleted = 0 LIMIT 1"),
                               {id});
    if (props.next())
        return Error{tr("predicate %1 still has props; delete them first")
                         .arg(predicate(id) ? predicate(id)->name : QString::number(id))};
    return setDeleted(L("Predicates"), id, true, tr("predicate"));
}

Result<Edit> Model::restorePredicate(Id id)
{
    return setDeleted(L("Predicates"), id, false, tr("predicate"));
}

// ---------------------------------------------------------------- props

Status Model::checkPropTerms(Id predicateId, const QList<Id> &terms) const
{
    std::optional<Predicate> p = predicate(predicateId);
    if (!p || p->deleted)
        return Error{tr("no predicate with ID %1").arg(predicateId)};
    if (terms.size() != p->slots.size())
        return Error{
            tr("%1 takes %2 terms, not %3").arg(p->name).arg(p->slots.size()).arg(terms.size())};
    for (qsizetype i = 0; i < terms.size(); ++i) {
        std::optional<Term> t = term(terms[i]);
        if (!t || t->deleted)
            return Error{
                tr("slot %1 of %2 names no term (ID %3)").arg(i + 1).arg(p->name).arg(terms[i])};
    }
    // Classification props define what fits, so they are not typed by their template.
    if (p->typeId != int(PredicateType::Classification))
        for (qsizetype i = 0; i < terms.size(); ++i)
            if (!fits(terms[i], p->slots[i]))
                return Error{tr("%1: '%2' does not fit slot %3 (expected %4 or a term below it)")
                                 .arg(propText(predicateId, terms), termName(terms[i]))
                                 .arg(i + 1)
                                 .arg(termName(p->slots[i]))};
    return {};
}

Result<Id> Model::insertProp(Writer &w, Id predicateId, const QList<Id> &terms)
{
    if (Status s = checkPropTerms(predicateId, terms); !s)
        return Error{s.error()};
    if (std::optional<Id> existing = findProp(predicateId, terms))
        return Error{
            tr("%1 already exists (prop %2)").arg(propText(predicateId, terms)).arg(*existing)};
    Result<Id> id = nextId(L("Props"));
    if (!id)
        return id;
    if (Status s = rows::insertProp(w, {*id, predicateId, terms, false}); !s)
        return Error{s.error()};
    if (isClassificationPredicate(predicateId))
        if (Status s = closureAddEdge(w, terms[0], terms[1]); !s)
            return Error{s.error()};
    return id;
}

Result<Edit> Model::createProp(Id predicateId, const QList<Id> &terms)
{
    return edit(tr("Create %1").arg(propText(predicateId, terms)),
                [&](Writer &w) { return insertProp(w, predicateId, terms); });
}

Result<Edit> Model::setPropTerms(Id propId, const QList<Id> &terms)
{
    std::optional<Prop> old = prop(propId);
    if (!old || old->deleted)
        return Error{tr("no prop with ID %1").arg(propId)};
    return edit(tr("Change %1 to %2")
                    .arg(propText(old->predicateId, old->terms), propText(old->predicateId, terms)),
                [&](Writer &w) -> Result<Id> {
                    if (Status s = checkPropTerms(old->predicateId, terms); !s)
                        return Error{s.error()};
                    if (std::optional<Id> other = findProp(old->predicateId, terms);
                        other && *other != propId)
                        return Error{tr("%1 already exists (prop %2)")
                                         .arg(propText(old->predicateId, terms))
                                         .arg(*other)};
                    for (qsizetype i = 0; i < terms.size(); ++i)
                        if (Status s = w.update(L("Props"), {propId, int(i + 1)},
                                                {{L("TermID"), terms[i]}});
                            !s)
                            return Error{s.error()};
                    if (isClassificationPredicate(old->predicateId)) {
                        if (Status s = closureRemoveEdge(w, old->terms[0]); !s)
                            return Error{s.error()};
                        if (Status s = closureAddEdge(w, terms[0], terms[1]); !s)
                            return Error{s.error()};
                    }
                    return propId;
                });
}

Result<Edit> Model::deleteProp(Id propId)
{
    std::optional<Prop> p = prop(propId);
    if (!p || p->deleted)
        return Error{tr("no prop with ID %1").arg(propId)};
    return edit(
        tr("Delete %1").arg(propText(p->predicateId, p->terms)), [&](Writer &w) -> Result<Id> {
            QSqlQuery used = runQuery(m_db,
                                      L("SELECT s.Name FROM ScriptConditions c JOIN Scripts s ON "
                                        "s.ID = c.ScriptID AND s.Deleted = 0 WHERE c.FactID = ? "
                                        "UNION SELECT t.Name FROM TaskGoals g JOIN Tasks t ON t.ID "
                                        "= g.TaskID AND t.Deleted = 0 WHERE g.FactID = ?"),
                                      {propId, propId});
            if (used.next())
                return Error{
                    tr("%1 is used by %2; remove that use first")
                        .arg(propText(p->predicateId, p->terms), used.value(0).toString())};
            for (int no = 1; no <= p->terms.size(); ++no)
                if (Status s = w.update(L("Props"), {propId, no}, {{L("Deleted"), 1}}); !s)
                    return Error{s.error()};
            if (isClassificationPredicate(p->predicateId) && p->terms.size() == 2)
                if (Status s = closureRemoveEdge(w, p->terms[0]); !s)
                    return Error{s.error()};
            return propId;
        });
}

Result<Edit> Model::restoreProp(Id propId)
{
    std::optional<Prop> p = prop(propId);
    if (!p || !p->deleted)
        return Error{tr("no deleted prop with ID %1").arg(propId)};
    return edit(tr("Restore %1").arg(propText(p->predicateId, p->terms)),
                [&](Writer &w) -> Result<Id> {
                    if (Status s = checkPropTerms(p->predicateId, p->terms); !s)
                        return Error{s.error()};
                    if (std::optional<Id> other = findProp(p->predicateId, p->terms))
                        return Error{tr("%1 already exists (prop %2)")
                                         .arg(propText(p->predicateId, p->terms))
                                         .arg(*other)};
                    for (int no = 1; no <= p->terms.size(); ++no)
                        if (Status s = w.update(L("Props"), {propId, no}, {{L("Deleted"), 0}}); !s)
                            return Error{s.error()};
                    if (isClassificationPredicate(p->predicateId))
                        if (Status s = closureAddEdge(w, p->terms[0], p->terms[1]); !s)
                            return Error{s.error()};
                    return propId;
                });
}

// ---------------------------------------------------------------- groups

Result<Edit> Model::createGroup(const QString &name, const QString &desc)
{
    return edit(tr("Create group %1").arg(name), [&](Writer &w) -> Result<Id> {
        if (Status s = checkName(tr("Group"), name); !s)
            return Error{s.error()};
        if (Status s = checkDesc(tr("group"), name, desc); !s)
            return Error{s.error()};
        if (std::optional<Id> other = groupId(name))
            return Error{tr("a group named '%1' already exists (ID %2)").arg(name).arg(*other)};
        Result<Id> id = nextId(L("Groups"));
        if (!id)
            return id;
        if (Status s = rows::insertGroup(w, {*id, name, desc, false}); !s)
            return Error{s.error()};
        return id;
    });
}

Result<Edit> Model::updateGroup(Id id, const QString &name, const QString &desc)
{
    std::optional<Group> g = group(id);
    if (!g)
        return Error{tr("no group with ID %1").arg(id)};
    return edit(tr("Change group %1").arg(groupLabel(id)), [&](Writer &w) -> Result<Id> {
        if (Status s = checkName(tr("Group"), name); !s)
            return Error{s.error()};
        if (Status s = checkDesc(tr("group"), name, desc); !s)
            return Error{s.error()};
        for (const Group &other : groups())
            if (other.id != id && other.name == name)
                return Error{
                    tr("a group named '%1' already exists (ID %2)").arg(name).arg(other.id)};
        if (Status s = w.update(L("Groups"), {id}, {{L("Name"), name}, {L("Desc"), desc}}); !s)
            return Error{s.error()};
        return id;
    });
}

Result<Edit> Model::deleteGroup(Id id)
{
    QSqlQuery used = runQuery(m_db,
                              L("SELECT t.Name FROM TaskGroups g JOIN Tasks t ON t.ID = "
                                "g.TaskID AND t.Deleted = 0 WHERE g.GroupID = ?"),
                              {id});
    if (used.next())
        return Error{tr("group %1 is the context of task %2; remove that use first")
                         .arg(groupLabel(id), used.value(0).toString())};
    return setDeleted(L("Groups"), id, true, tr("group"));
}

Result<Edit> Model::restoreGroup(Id id)
{
    return setDeleted(L("Groups"), id, false, tr("group"));
}

Status Model::insertMembership(Writer &w, Id groupId, Id propId, int validity)
{
    if (validity < 0 || validity > 100)
        return Error{tr("validity %1 is out of range (expected 0..100)").arg(validity)};
    if (!group(groupId))
        return Error{tr("no group with ID %1").arg(groupId)};
    std::optional<Prop> p = prop(propId);
    if (!p || p->deleted)
        return Error{tr("no prop with ID %1").arg(propId)};
    auto row = w.fetch(L("PropGroups"), {groupId, propId});
    if (!row)
        return Error{row.error()};
    if (row.value())
        return w.update(L("PropGroups"), {groupId, propId},
                        {{L("PropValidity"), validity}, {L("Deleted"), 0}});
    return w.insert(
        L("PropGroups"),
        {{L("GroupID"), groupId}, {L("PropID"), propId}, {L("PropValidity"), validity}});
}

Result<Edit> Model::setValidity(Id groupId, Id propId, int validity)
{
    std::optional<Prop> p = prop(propId);
    const QString text = p ? propText(p->predicateId, p->terms) : QString::number(propId);
    return edit(tr("Set validity of %1 in %2 to %3").arg(text, groupLabel(groupId)).arg(validity),
                [&](Writer &w) -> Result<Id> {
                    if (Status s = insertMembership(w, groupId, propId, validity); !s)
                        return Error{s.error()};
                    return propId;
                });
}

Result<Edit> Model::removeFromGroup(Id groupId, Id propId)
{
    std::optional<Prop> p = prop(propId);
    const QString text = p ? propText(p->predicateId, p->terms) : QString::number(propId);
    return edit(
        tr("Remove %1 from %2").arg(text, groupLabel(groupId)), [&](Writer &w) -> Result<Id> {
            if (!validity(groupId, propId))
                return Error{tr("%1 is not in group %2").arg(text, groupLabel(groupId))};
            if (Status s = w.update(L("PropGroups"), {groupId, propId}, {{L("Deleted"), 1}}); !s)
                return Error{s.error()};
            return propId;
        });
}

QString Model::readOnlyReason(const Database &db)
{
    if (!db.isServer() || db.mayWrite())
        return {};
    const Result<ServerLocation> where = parseServerLocation(db.path());
    if (!where)
        return {};
    return tr("You (%1) may only read the model “%2” on %3: your role has no privilege to write "
              "it (ask the server's administrator for %4)")
        .arg(db.serverRole(), where->model, where->hostName(), QLatin1String(Database::EditorRole));
}

} // namespace sema
