#include "model.h"
#include "model/sqlutil.h"
#include "store/database.h"
#include "util/text.h"

#include <QMap>

namespace sema {

Model::Model(Database &db, QString user)
    : m_db(db)
    , m_user(std::move(user))
{}

// ---------------------------------------------------------------- terms

QList<Term> Model::terms() const
{
    QList<Term> out;
    QSqlQuery q = runQuery(
        m_db, L("SELECT ID, Name, %1 FROM Terms WHERE %2 ORDER BY ID")
                  .arg(column(m_db, L("Terms"), L("Desc"), L("''")), m_db.live(L("Terms"))));
    while (q.next())
        out.append({q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(), false});
    return out;
}

std::optional<Term> Model::term(Id id) const
{
    QSqlQuery q = runQuery(m_db,
                           L("SELECT ID, Name, %1, %2 FROM Terms WHERE ID = ?")
                               .arg(column(m_db, L("Terms"), L("Desc"), L("''")),
                                    column(m_db, L("Terms"), L("Deleted"), L("0"))),
                           {id});
    if (!q.next())
        return std::nullopt;
    return Term{q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(),
                q.value(3).toInt() != 0};
}

std::optional<Id> Model::termId(const QString &name) const
{
    QSqlQuery q = runQuery(
        m_db,
        L("SELECT ID FROM Terms WHERE Name = ? AND %1 ORDER BY ID").arg(m_db.live(L("Terms"))),
        {name});
    if (!q.next())
        return std::nullopt;
    return q.value(0).toLongLong();
}

QString Model::termName(Id id) const
{
    QSqlQuery q = runQuery(m_db, L("SELECT Name FROM Terms WHERE ID = ?"), {id});
    return q.next() ? q.value(0).toString() : QString::number(id);
}

QHash<QString, Id> Model::termIdsByName() const
{
    QHash<QString, Id> out;
    QSqlQuery q = runQuery(
        m_db, L("SELECT Name, ID FROM Terms WHERE %1 ORDER BY ID DESC").arg(m_db.live(L("Terms"))));
    while (q.next())
        out.insert(q.value(0).toString(), q.value(1).toLongLong());
    return out;
}

// ---------------------------------------------------------------- predicates

namespace {

// The first column of every row.
QList<Id> ids(QSqlQuery q)
{
    QList<Id> out;
    while (q.next())
        out << q.value(0).toLongLong();
    return out;
}

QList<Predicate> readPredicates(const Database &db, const QString &where, const QVariantList &binds)
{
    QList<Predicate> out;
    QHash<Id, qsizetype> index;
    QSqlQuery q = runQuery(db,
                           L("SELECT ID, Name, %1, TypeID, TermCount, %2 FROM Predicates WHERE %3 "
                             "ORDER BY ID")
                               .arg(column(db, L("Predicates"), L("Desc"), L("''")),
                                    column(db, L("Predicates"), L("Deleted"), L("0")), where),
                           binds);
    while (q.next()) {
        Predicate p;
        p.id = q.value(0).toLongLong();
        p.name = q.value(1).toString();
        p.desc = q.value(2).toString();
        p.typeId = q.value(3).toInt();
        p.slots.resize(qMax(0, q.value(4).toInt()));
        p.deleted = q.value(5).toInt() != 0;
        index.insert(p.id, out.size());
        out.append(p);
    }
    if (out.isEmpty() || !db.hasTable(L("PredicateTerms")))
        return out;
    const QString filter = out.size() == 1 ? L("PredicateID = %1").arg(out.first().id) : L("TRUE");
    QSqlQuery t = runQuery(db, L("SELECT PredicateID, TermNo, TermID FROM PredicateTerms WHERE "
                                 "%1 AND %2 ORDER BY PredicateID, TermNo")
                                   .arg(filter, db.live(L("PredicateTerms"))));
    while (t.next()) {
        auto it = index.find(t.value(0).toLongLong());
        if (it == index.end())
            continue;
        Predicate &p = out[*it];
        const int no = t.value(1).toInt();
        if (no >= 1 && no <= p.slots.size())
            p.slots[no - 1] = t.value(2).toLongLong();
        else if (no > p.slots.size()) {
            // TermCount disagrees with the slots: keep every slot the file has, so the
            // checks can report it and nothing is lost.
            p.slots.resize(no);
            p.slots[no - 1] = t.value(2).toLongLong();
        }
    }
    return out;
}

} // namespace

QList<Predicate> Model::predicates() const
{
    return readPredicates(m_db, m_db.live(L("Predicates")), {});
}

std::optional<Predicate> Model::predicate(Id id) const
{
    const QList<Predicate> list = readPredicates(m_db, L("ID = ?"), {id});
    if (list.isEmpty())
        return std::nullopt;
    return list.first();
}

std::optional<Id> Model::predicateId(const QString &name) const
{
    QSqlQuery q = runQuery(m_db,
                           L("SELECT ID FROM Predicates WHERE Name = ? AND %1 ORDER BY ID")
                               .arg(m_db.live(L("Predicates"))),
                           {name});
    if (!q.next())
        return std::nullopt;
    return q.value(0).toLongLong();
}

QHash<int, QString> Model::predicateTypes() const
{
    QHash<int, QString> out;
    if (!m_db.hasTable(L("PredicateTypes")))
        return out;
    QSqlQuery q = runQuery(m_db, L("SELECT ID, Name FROM PredicateTypes"));
    while (q.next())
        out.insert(q.value(0).toInt(), q.value(1).toString());
    return out;
}

QString Model::predicateTypeName(int typeId) const
{
    return predicateTypes().value(typeId, QString::number(typeId));
}

// ---------------------------------------------------------------- props

namespace {

void readProps(const Database &db,
               const QString &where,
               const QVariantList &binds,
               const std::function<void(Prop &&)> &sink)
{
    QSqlQuery q = runQuery(db,
                           L("SELECT ID, TermNo, PredicateID, TermID, %1 FROM Props WHERE %2 "
                             "ORDER BY ID, TermNo")
                               .arg(column(db, L("Props"), L("Deleted"), L("0")), where),
                           binds);
    Prop cur;
    bool have = false;
    while (q.next()) {
        const Id id = q.value(0).toLongLong();
        if (!have || id != cur.id) {
            if (have)
                sink(std::move(cur));
            cur = Prop{id, q.value(2).toLongLong(), {}, q.value(4).toInt() != 0};
            have = true;
        }
        const int no = q.value(1).toInt();
        if (no >= 1) {
            if (cur.terms.size() < no)
                cur.terms.resize(no);
            cur.terms[no - 1] = q.value(3).toLongLong();
        }
    }
    if (have)
        sink(std::move(cur));
}

} // namespace

QList<Prop> Model::props() const
{
    QList<Prop> out;
    readProps(m_db, m_db.live(L("Props")), {}, [&](Prop &&p) { out.append(std::move(p)); });
    return out;
}

std::optional<Prop> Model::prop(Id id) const
{
    std::optional<Prop> out;
    readProps(m_db, L("ID = ?"), {id}, [&](Prop &&p) { out = std::move(p); });
    return out;
}

std::optional<Id> Model::findProp(Id predicateId, const QList<Id> &terms) const
{
    if (terms.isEmpty())
        return std::nullopt;
    // Candidates share slot 1; the rest is compared in memory. The unary + keeps
    // SQLite on Props_Term: through Props_Predicate it would visit every prop of
    // the predicate (100k ЭТО props: 22 ms instead of 0.03 ms).
    QSqlQuery q = runQuery(m_db,
                           L("SELECT ID FROM Props WHERE TermNo = 1 AND TermID = ? AND "
                             "+PredicateID = ? AND %1 ORDER BY ID")
                               .arg(m_db.live(L("Props"))),
                           {terms.first(), predicateId});
    QList<Id> candidates;
    while (q.next())
        candidates << q.value(0).toLongLong();
    for (Id c : std::as_const(candidates)) {
        std::optional<Prop> p = prop(c);
        if (p && p->terms == terms)
            return c;
    }
    return std::nullopt;
}

QString Model::propText(Id predicateId, const QList<Id> &terms) const
{
    std::optional<Predicate> p = predicate(predicateId);
    QStringList names;
    for (Id t : terms)
        names << termName(t);
    return (p ? p->name : QString::number(predicateId)) + QLatin1Char('(') +
           names.join(QStringLiteral(", ")) + QLatin1Char(')');
}

// ---------------------------------------------------------------- groups

QList<Group> Model::groups() const
{
    QList<Group> out;
    if (m_db.hasTable(L("Groups"))) {
        QSqlQuery q = runQuery(
            m_db, L("SELECT ID, Name, %1 FROM Groups WHERE %2 ORDER BY ID")
                      .arg(column(m_db, L("Groups"), L("Desc"), L("''")), m_db.live(L("Groups"))));
        while (q.next())
            out.append(
                {q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(), false});
    } else if (m_db.hasTable(L("PropGroups"))) {
        QSqlQuery q = runQuery(m_db, L("SELECT DISTINCT GroupID FROM PropGroups WHERE %1 ORDER BY "
                                       "GroupID")
                                         .arg(m_db.live(L("PropGroups"))));
        while (q.next())
            out.append({q.value(0).toLongLong(), {}, {}, false});
    }
    return out;
}

std::optional<Group> Model::group(Id id) const
{
    for (const Group &g : groups())
        if (g.id == id)
            return g;
    return std::nullopt;
}

std::optional<Id> Model::groupId(const QString &nameOrId) const
{
    const QList<Group> all = groups();
    for (const Group &g : all)
        if (!g.name.isEmpty() && g.name == nameOrId)
            return g.id;
    bool numeric = false;
    const Id id = nameOrId.toLongLong(&numeric);
    if (numeric)
        for (const Group &g : all)
            if (g.id == id)
                return id;
    return std::nullopt;
}

QString Model::groupLabel(Id id) const
{
    std::optional<Group> g = group(id);
    return g && !g->name.isEmpty() ? g->name : QString::number(id);
}

QList<Membership> Model::memberships() const
{
    QList<Membership> out;
    if (!m_db.hasTable(L("PropGroups")))
        return out;
    QSqlQuery q = runQuery(m_db, L("SELECT GroupID, PropID, PropValidity FROM PropGroups WHERE %1 "
                                   "ORDER BY GroupID, PropID")
                                     .arg(m_db.live(L("PropGroups"))));
    while (q.next())
        out.append({q.value(0).toLongLong(), q.value(1).toLongLong(), q.value(2).toInt()});
    return out;
}

QList<Membership> Model::memberships(Id groupId) const
{
    QList<Membership> out;
    if (!m_db.hasTable(L("PropGroups")))
        return out;
    QSqlQuery q = runQuery(m_db,
                           L("SELECT GroupID, PropID, PropValidity FROM PropGroups WHERE "
                             "GroupID = ? AND %1 ORDER BY PropID")
                               .arg(m_db.live(L("PropGroups"))),
                           {groupId});
    while (q.next())
        out.append({q.value(0).toLongLong(), q.value(1).toLongLong(), q.value(2).toInt()});
    return out;
}

QList<Id> Model::propsWithTerm(Id term) const
{
    return ids(runQuery(m_db,
                        L("SELECT DISTINCT ID FROM Props WHERE TermID = ? AND %1 ORDER BY ID")
                            .arg(m_db.live(L("Props"))),
                        {term}));
}

QList<Id> Model::propsOfPredicate(Id predicateId) const
{
    return ids(runQuery(m_db,
                        L("SELECT ID FROM Props WHERE PredicateID = ? AND TermNo = 1 AND %1 "
                          "ORDER BY ID")
                            .arg(m_db.live(L("Props"))),
                        {predicateId}));
}

QList<Membership> Model::membershipsOfProp(Id propId) const
{
    QList<Membership> out;
    if (!m_db.hasTable(L("PropGroups")))
        return out;
    QSqlQuery q = runQuery(m_db,
                           L("SELECT GroupID, PropID, PropValidity FROM PropGroups WHERE "
                             "PropID = ? AND %1 ORDER BY GroupID")
                               .arg(m_db.live(L("PropGroups"))),
                           {propId});
    while (q.next())
        out.append({q.value(0).toLongLong(), q.value(1).toLongLong(), q.value(2).toInt()});
    return out;
}

QHash<Id, int> Model::membershipCounts() const
{
    QHash<Id, int> out;
    if (!m_db.hasTable(L("PropGroups")))
        return out;
    QSqlQuery q = runQuery(m_db, L("SELECT GroupID, COUNT(*) FROM PropGroups WHERE %1 GROUP BY "
                                   "GroupID")
                                     .arg(m_db.live(L("PropGroups"))));
    while (q.next())
        out.insert(q.value(0).toLongLong(), q.value(1).toInt());
    return out;
}

std::optional<int> Model::validity(Id groupId, Id propId) const
{
    if (!m_db.hasTable(L("PropGroups")))
        return std::nullopt;
    QSqlQuery q = runQuery(m_db,
                           L("SELECT PropValidity FROM PropGroups WHERE GroupID = ? AND "
                             "PropID = ? AND %1")
                               .arg(m_db.live(L("PropGroups"))),
                           {groupId, propId});
    if (!q.next())
        return std::nullopt;
    return q.value(0).toInt();
}

// ---------------------------------------------------------------- classification

QList<Id> Model::classificationPredicates() const
{
    QList<Id> out;
    QSqlQuery q = runQuery(m_db, L("SELECT ID FROM Predicates WHERE TypeID = %1 AND %2 ORDER BY ID")
                                     .arg(int(PredicateType::Classification))
                                     .arg(m_db.live(L("Predicates"))));
    while (q.next())
        out << q.value(0).toLongLong();
    return out;
}

bool Model::isClassificationPredicate(Id predicateId) const
{
    std::optional<Predicate> p = predicate(predicateId);
    return p && p->typeId == int(PredicateType::Classification);
}

namespace {

// Edges of the classification DAG: slot 1 of a live classification prop is
// the subclass, slot 2 the superclass. Driven by Props_Term from the given
// term (the + keeps the planner off the per-predicate index).
QString edgeSql(const Database &db, const char *select, const char *given)
{
    return L("SELECT DISTINCT %1 FROM Props p1 JOIN Props p2 ON p2.ID = p1.ID AND p2.TermNo = 2 "
             "AND %2 JOIN Predicates pr ON pr.ID = +p1.PredicateID AND pr.TypeID = 2 AND %3 "
             "WHERE p1.TermNo = 1 AND %4 AND %5 = ?")
        .arg(L(select), db.live(L("Props"), L("p2")), db.live(L("Predicates"), L("pr")),
             db.live(L("Props"), L("p1")), L(given));
}

} // namespace

QList<std::pair<Id, Id>> Model::classificationEdges() const
{
    // Driven by the few classification predicates through Props_Predicate, in
    // that order (the other way round scans Props).
    QSqlQuery q =
        runQuery(m_db, L("SELECT DISTINCT p1.TermID, p2.TermID FROM Predicates pr %4 Props p1 "
                         "ON p1.PredicateID = pr.ID AND p1.TermNo = 1 AND %1 %4 Props p2 ON "
                         "p2.ID = p1.ID AND p2.TermNo = 2 AND %2 WHERE pr.TypeID = 2 AND %3")
                           .arg(m_db.live(L("Props"), L("p1")), m_db.live(L("Props"), L("p2")),
                                m_db.live(L("Predicates"), L("pr")), m_db.orderedJoin()));
    QList<std::pair<Id, Id>> out;
    while (q.next())
        out.emplace_back(q.value(0).toLongLong(), q.value(1).toLongLong());
    return out;
}

QList<Id> Model::superclasses(Id t) const
{
    return ids(runQuery(m_db, edgeSql(m_db, "p2.TermID", "p1.TermID"), {t}));
}

QList<Id> Model::subclasses(Id t) const
{
    return ids(runQuery(m_db, edgeSql(m_db, "p1.TermID", "p2.TermID"), {t}));
}

QList<Id> Model::ancestors(Id t) const
{
    return ids(runQuery(m_db,
                        L("SELECT TermTypeID FROM TermTypes WHERE TermID = ? AND %1")
                            .arg(m_db.live(L("TermTypes"))),
                        {t}));
}

QList<Id> Model::descendants(Id t) const
{
    return ids(runQuery(m_db,
                        L("SELECT TermID FROM TermTypes WHERE TermTypeID = ? AND %1")
                            .arg(m_db.live(L("TermTypes"))),
                        {t}));
}

bool Model::fits(Id t, Id type) const
{
    if (t == type)
        return true;
    QSqlQuery q = runQuery(m_db,
                           L("SELECT 1 FROM TermTypes WHERE TermTypeID = ? AND TermID = ? "
                             "AND %1")
                               .arg(m_db.live(L("TermTypes"))),
                           {type, t});
    return q.next();
}

// ---------------------------------------------------------------- stats

namespace {

qint64 countOf(const Database &db, const QString &sql)
{
    QSqlQuery q = runQuery(db, sql);
    return q.next() ? q.value(0).toLongLong() : 0;
}

// "SELECT COUNT(*) FROM table WHERE <live>"
qint64 liveRows(const Database &db, const char *table)
{
    return countOf(db, L("SELECT COUNT(*) FROM %1 WHERE %2").arg(L(table), db.live(L(table))));
}

} // namespace

Stats Model::stats() const
{
    Stats s = elementCounts();
    s.termTypes = liveRows(m_db, "TermTypes");
    s.typeTerms = countOf(m_db, L("SELECT COUNT(DISTINCT TermTypeID) FROM TermTypes WHERE %1")
                                    .arg(m_db.live(L("TermTypes"))));
    s.props = countOf(
        m_db, L("SELECT COUNT(DISTINCT ID) FROM Props WHERE %1").arg(m_db.live(L("Props"))));
    s.propRows = liveRows(m_db, "Props");
    if (m_db.hasTable(L("PropGroups")))
        s.memberships = liveRows(m_db, "PropGroups");
    if (m_db.hasColumn(L("Terms"), L("Deleted")))
        s.deleted = countOf(m_db, L("SELECT COUNT(*) FROM Terms WHERE Deleted <> 0"));
    return s;
}

Stats Model::elementCounts() const
{
    Stats s;
    s.terms = liveRows(m_db, "Terms");
    s.predicates = liveRows(m_db, "Predicates");
    s.groups = groups().size();
    if (m_db.hasTable(L("Rules")))
        for (int t = 1; t <= RuleTypeCount; ++t)
            s.rules[t - 1] = countOf(m_db, L("SELECT COUNT(*) FROM Rules WHERE TypeID = %1 AND %2")
                                               .arg(t)
                                               .arg(m_db.live(L("Rules"))));
    if (m_db.hasTable(L("Scripts")))
        s.scripts = liveRows(m_db, "Scripts");
    if (m_db.hasTable(L("Tasks")))
        s.tasks = countOf(m_db, L("SELECT COUNT(*) FROM Tasks WHERE Deleted = 0"));
    return s;
}

} // namespace sema
