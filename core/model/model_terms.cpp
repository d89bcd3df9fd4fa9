// Edits of terms and of the classification, and the TermTypes closure they maintain.
#include "model.h"
#include "model/rows.h"
#include "model/sqlutil.h"
#include "model/uses.h"
#include "model/validation.h"
#include "store/database.h"
#include "store/writer.h"
#include "util/text.h"

#include <QHash>

#include <algorithm>
#include <functional>

namespace sema {

Result<Id> Model::nextId(const QString &table, const QString &column) const
{
    QString sql = L("SELECT COALESCE(MAX(%1), 0) AS n FROM %2").arg(schema::sqlName(column), table);
    QVariantList binds;
    // An undone creation removes the element's rows, but its history stays: the
    // ID is not given to another element, whose history it would then show.
    if (column == QLatin1String("ID") && history::isKept(m_db)) {
        sql += L(" UNION ALL SELECT COALESCE(MAX(ElementID), 0) FROM HistoryElements WHERE "
                 "ElementTable = ?");
        binds << table;
    }
    QSqlQuery q = runQuery(m_db, L("SELECT MAX(n) + 1 FROM (%1) AS ids").arg(sql), binds);
    if (!q.next())
        return Error{tr("%1: cannot read table %2").arg(m_db.path(), table)};
    return q.value(0).toLongLong();
}

Status Model::checkName(const QString &what, const QString &name) const
{
    if (name.trimmed().isEmpty())
        return Error{tr("%1 name is empty (expected a name such as Шкаф-Платяной)").arg(what)};
    if (name.contains(QLatin1Char('\n')) || name.contains(QLatin1Char('\r')))
        return Error{tr("%1 name '%2' contains a line break").arg(what, name)};
    return {};
}

// ---------------------------------------------------------------- terms

Result<Id> Model::insertTerm(Writer &w, const QString &name, const QString &desc)
{
    if (Status s = checkName(tr("Term"), name); !s)
        return Error{s.error()};
    if (Status s = validation::checkDesc(tr("term"), name, desc); !s)
        return Error{s.error()};
    if (std::optional<Id> existing = termId(name))
        return Error{tr("a term named '%1' already exists (ID %2)").arg(name).arg(*existing)};
    Result<Id> id = nextId(L("Terms"));
    if (!id)
        return id;
    if (Status s = rows::insertTerm(w, {*id, name, desc, false}); !s)
        return Error{s.error()};
    return id;
}

Result<Edit> Model::createTerm(const QString &name, const QString &desc)
{
    return edit(tr("Create term %1").arg(name),
                [&](Writer &w) { return insertTerm(w, name, desc); });
}

Result<Edit> Model::renameTerm(Id id, const QString &name)
{
    std::optional<Term> t = term(id);
    if (!t || t->deleted)
        return Error{tr("no term with ID %1").arg(id)};
    return edit(tr("Rename term %1 to %2").arg(t->name, name), [&](Writer &w) -> Result<Id> {
        if (Status s = checkName(tr("Term"), name); !s)
            return Error{s.error()};
        if (std::optional<Id> other = termId(name); other && *other != id)
            return Error{tr("a term named '%1' already exists (ID %2)").arg(name).arg(*other)};
        if (Status s = w.update(L("Terms"), {id}, {{L("Name"), name}}); !s)
            return Error{s.error()};
        return id;
    });
}

Result<Edit> Model::describeTerm(Id id, const QString &desc)
{
    std::optional<Term> t = term(id);
    if (!t || t->deleted)
        return Error{tr("no term with ID %1").arg(id)};
    return edit(tr("Describe term %1").arg(t->name), [&](Writer &w) -> Result<Id> {
        if (Status s = validation::checkDesc(tr("term"), t->name, desc); !s)
            return Error{s.error()};
        if (Status s = w.update(L("Terms"), {id}, {{L("Desc"), desc}}); !s)
            return Error{s.error()};
        return id;
    });
}

// Where a term is used other than in props, for a refusal that says what to fix.
QStringList termUses(const Database &db, Id id)
{
    QStringList uses;
    QSqlQuery p = runQuery(db,
                           L("SELECT DISTINCT pr.Name, pt.TermNo FROM PredicateTerms pt JOIN "
                             "Predicates pr ON pr.ID = pt.PredicateID AND pr.Deleted = 0 WHERE "
                             "pt.TermID = ?"),
                           {id});
    while (p.next())
        uses << Model::tr("predicate %1 (slot %2)")
                    .arg(p.value(0).toString(), p.value(1).toString());
    QSqlQuery r = runQuery(db,
                           L("SELECT DISTINCT r.Name FROM Rules r WHERE r.Deleted = 0 AND "
                             "(r.ID IN (SELECT RuleID FROM RuleVariables WHERE VarTermID = ?) "
                             "OR r.ID IN (SELECT RuleID FROM RuleStatements WHERE TermID = ?))"),
                           {id, id});
    while (r.next())
        uses << Model::tr("rule %1").arg(r.value(0).toString());
    QSqlQuery s = runQuery(db,
                           L("SELECT DISTINCT s.Name FROM Scripts s JOIN ScriptActionTerms t "
                             "ON t.ScriptID = s.ID WHERE s.Deleted = 0 AND t.TermID = ?"),
                           {id});
    while (s.next())
        uses << Model::tr("script %1").arg(s.value(0).toString());
    return uses;
}

// Props (live) that name the term in any slot.
QList<Id> propsNamingTerm(const Database &db, Id term, bool deleted)
{
    QList<Id> out;
    QSqlQuery q = runQuery(db,
                           L("SELECT DISTINCT ID FROM Props WHERE TermID = ? AND Deleted = ? "
                             "ORDER BY ID"),
                           {term, deleted ? 1 : 0});
    while (q.next())
        out << q.value(0).toLongLong();
    return out;
}

// Scripts and tasks that name a prop as a fact.
QStringList propUses(const Database &db, Id propId)
{
    QStringList uses;
    QSqlQuery s = runQuery(db,
                           L("SELECT DISTINCT s.Name, c.StepNo FROM ScriptConditions c JOIN "
                             "Scripts s ON s.ID = c.ScriptID AND s.Deleted = 0 WHERE c.FactID "
                             "= ?"),
                           {propId});
    while (s.next())
        uses << Model::tr("script %1 (step %2)").arg(s.value(0).toString(), s.value(1).toString());
    QSqlQuery t = runQuery(db,
                           L("SELECT DISTINCT t.Name FROM TaskGoals g JOIN Tasks t ON t.ID = "
                             "g.TaskID AND t.Deleted = 0 WHERE g.FactID = ?"),
                           {propId});
    while (t.next())
        uses << Model::tr("task %1").arg(t.value(0).toString());
    return uses;
}

static Status setPropDeleted(Writer &w, const Prop &p, bool deleted)
{
    for (int no = 1; no <= p.terms.size(); ++no)
        if (Status s = w.update(L("Props"), {p.id, no}, {{L("Deleted"), deleted ? 1 : 0}}); !s)
            return s;
    return {};
}

QString usesText(const QStringList &uses)
{
    QStringList shown = uses.mid(0, 3);
    QString text = shown.join(QStringLiteral(", "));
    if (uses.size() > 3)
        text += Model::tr(" and %n more", nullptr, int(uses.size() - 3));
    return text;
}

Result<Edit> Model::deleteTerm(Id id)
{
    std::optional<Term> t = term(id);
    if (!t || t->deleted)
        return Error{tr("no term with ID %1").arg(id)};
    if (id == RootTermId)
        return Error{
            tr("'%1' is the root of the classification and cannot be deleted").arg(t->name)};
    return edit(tr("Delete term %1").arg(t->name), [&](Writer &w) -> Result<Id> {
        if (const QStringList uses = termUses(m_db, id); !uses.isEmpty())
            return Error{tr("term '%1' is used by %2; remove those uses first")
                             .arg(t->name, usesText(uses))};
        const QList<Id> ids = propsNamingTerm(m_db, id, false);
        QList<Prop> edges;
        for (Id pid : ids) {
            std::optional<Prop> p = prop(pid);
            if (!p)
                continue;
            if (const QStringList uses = propUses(m_db, pid); !uses.isEmpty())
                return Error{tr("term '%1' appears in %2, used by %3; remove those uses first")
                                 .arg(t->name, propText(p->predicateId, p->terms), usesText(uses))};
            if (Status s = setPropDeleted(w, *p, true); !s)
                return Error{s.error()};
            if (isClassificationPredicate(p->predicateId) && p->terms.size() == 2)
                edges << *p;
        }
        for (const Prop &e : std::as_const(edges))
            if (Status s = closureRemoveEdge(w, e.terms[0]); !s)
                return Error{s.error()};
        // The term and its props share one RecDate, which is how restoreTerm finds them.
        if (Status s = w.update(L("Terms"), {id}, {{L("Deleted"), 1}}); !s)
            return Error{s.error()};
        return id;
    });
}

Result<Edit> Model::restoreTerm(Id id)
{
    std::optional<Term> t = term(id);
    if (!t || !t->deleted)
        return Error{tr("no deleted term with ID %1").arg(id)};
    QSqlQuery q = runQuery(m_db, L("SELECT RecDate FROM Terms WHERE ID = ?"), {id});
    const QString deletedAt = q.next() ? q.value(0).toString() : QString();
    return edit(tr("Restore term %1").arg(t->name), [&](Writer &w) -> Result<Id> {
        if (std::optional<Id> other = termId(t->name))
            return Error{tr("a term named '%1' already exists (ID %2); rename it first")
                             .arg(t->name)
                             .arg(*other)};
        if (Status s = w.update(L("Terms"), {id}, {{L("Deleted"), 0}}); !s)
            return Error{s.error()};
        for (Id pid : propsNamingTerm(m_db, id, true)) {
            QSqlQuery d =
                runQuery(m_db, L("SELECT RecDate FROM Props WHERE ID = ? AND TermNo = 1"), {pid});
            if (!d.next() || d.value(0).toString() != deletedAt)
                continue;
            std::optional<Prop> p = prop(pid);
            bool allLive = true;
            for (Id tid : p->terms) {
                std::optional<Term> other = term(tid);
                allLive = allLive && other && !other->deleted;
            }
            if (!allLive)
                continue;
            if (Status s = setPropDeleted(w, *p, false); !s)
                return Error{s.error()};
            if (isClassificationPredicate(p->predicateId) && p->terms.size() == 2)
                if (Status s = closureAddEdge(w, p->terms[0], p->terms[1]); !s)
                    return Error{s.error()};
        }
        return id;
    });
}

// ---------------------------------------------------------------- classification

namespace {

// A path child ⇝ … ⇝ target down the subclass edges, for the cycle message.
QList<Id> pathDown(const Model &m, Id from, Id target)
{
    QHash<Id, Id> cameFrom;
    QList<Id> queue{from};
    cameFrom.insert(from, from);
    for (qsizetype i = 0; i < queue.size(); ++i) {
        const Id n = queue[i];
        if (n == target) {
            QList<Id> path{n};
            for (Id c = n; c != from;) {
                c = cameFrom.value(c);
                path.prepend(c);
            }
            return path;
        }
        for (Id s : m.subclasses(n))
            if (!cameFrom.contains(s)) {
                cameFrom.insert(s, n);
                queue << s;
            }
    }
    return {from, target};
}

} // namespace

Result<Edit> Model::addSuperclass(Id child, Id parent, std::optional<Id> groupId)
{
    std::optional<Term> c = term(child), p = term(parent);
    if (!c || c->deleted)
        return Error{tr("no term with ID %1").arg(child)};
    if (!p || p->deleted)
        return Error{tr("no term with ID %1").arg(parent)};
    std::optional<Id> predicateId;
    if (isClassificationPredicate(ClassificationPredicateId))
        predicateId = ClassificationPredicateId;
    else if (const QList<Id> cls = classificationPredicates(); !cls.isEmpty())
        predicateId = cls.first();
    if (!predicateId)
        return Error{tr("the model has no classification predicate (such as ЭТО)")};
    return edit(tr("Add superclass %1 → %2").arg(c->name, p->name), [&](Writer &w) -> Result<Id> {
        Result<Id> prop = insertProp(w, *predicateId, {child, parent});
        if (!prop)
            return prop;
        if (groupId)
            if (Status s = insertMembership(w, *groupId, *prop, 100); !s)
                return Error{s.error()};
        return prop;
    });
}

Result<Edit> Model::removeSuperclass(Id child, Id parent)
{
    std::optional<Term> c = term(child), p = term(parent);
    if (!c || !p)
        return Error{tr("no such terms: %1, %2").arg(child).arg(parent)};
    return edit(
        tr("Remove superclass %1 → %2").arg(c->name, p->name), [&](Writer &w) -> Result<Id> {
            bool found = false;
            for (Id pred : classificationPredicates()) {
                while (std::optional<Id> pid = findProp(pred, {child, parent})) {
                    if (const QStringList uses = propUses(m_db, *pid); !uses.isEmpty())
                        return Error{tr("%1 is used by %2; remove those uses first")
                                         .arg(propText(pred, {child, parent}), usesText(uses))};
                    if (Status s = setPropDeleted(w, *prop(*pid), true); !s)
                        return Error{s.error()};
                    found = true;
                }
            }
            if (!found)
                return Error{tr("'%1' is not a direct superclass of '%2'").arg(p->name, c->name)};
            if (Status s = closureRemoveEdge(w, child); !s)
                return Error{s.error()};
            return child;
        });
}

Status Model::closureAddEdge(Writer &w, Id child, Id parent)
{
    if (child == parent || fits(parent, child)) {
        QStringList names;
        for (Id t : pathDown(*this, child, parent))
            names << termName(t);
        names << termName(child);
        return Error{
            tr("'%1' это '%2' would make a classification cycle: %3")
                .arg(termName(child), termName(parent), names.join(QStringLiteral(" → ")))};
    }
    QList<Id> above = ancestors(parent);
    above.prepend(parent);
    QList<Id> below = descendants(child);
    below.prepend(child);
    // The rows the subtree has already (one query), so only new pairs are written.
    QSet<QPair<Id, Id>> have;
    QSqlQuery q = runQuery(m_db,
                           L("SELECT TermTypeID, TermID FROM TermTypes WHERE TermID IN (SELECT "
                             "TermID FROM TermTypes WHERE TermTypeID = ? UNION SELECT ?)"),
                           {child, child});
    while (q.next())
        have.insert({q.value(0).toLongLong(), q.value(1).toLongLong()});
    for (Id a : std::as_const(above))
        for (Id d : std::as_const(below))
            if (!have.contains({a, d}))
                if (Status s = w.insertRow(L("TermTypes"), {a, d}); !s)
                    return s;
    return {};
}

Status Model::closureRemoveEdge(Writer &w, Id child)
{
    // Only the ancestors of child and of what is below it can change; every
    // other term keeps its TermTypes rows. The subtree's edges and rows are read
    // with one query each, not one per term.
    QList<Id> affected = descendants(child);
    affected.prepend(child);
    const QSet<Id> inside(affected.cbegin(), affected.cend());
    const QString subtree = L("(SELECT TermID FROM TermTypes WHERE TermTypeID = ? UNION SELECT ?)");
    QHash<Id, QSet<Id>> parents, current;
    {
        QSqlQuery q = runQuery(
            m_db,
            L("SELECT p1.TermID, p2.TermID FROM Props p1 JOIN Props p2 ON p2.ID = p1.ID AND "
              "p2.TermNo = 2 AND p2.Deleted = 0 JOIN Predicates pr ON pr.ID = +p1.PredicateID AND "
              "pr.TypeID = 2 AND pr.Deleted = 0 WHERE p1.TermNo = 1 AND p1.Deleted = 0 AND "
              "p1.TermID IN %1")
                .arg(subtree),
            {child, child});
        while (q.next())
            parents[q.value(0).toLongLong()].insert(q.value(1).toLongLong());
        QSqlQuery rows = runQuery(
            m_db, L("SELECT TermTypeID, TermID FROM TermTypes WHERE TermID IN %1").arg(subtree),
            {child, child});
        while (rows.next())
            current[rows.value(1).toLongLong()].insert(rows.value(0).toLongLong());
    }
    QHash<Id, QSet<Id>> fresh;
    std::function<const QSet<Id> &(Id)> compute = [&](Id n) -> const QSet<Id> & {
        auto it = fresh.find(n);
        if (it != fresh.end())
            return *it;
        QSet<Id> result;
        for (Id p : parents.value(n)) {
            result.insert(p);
            if (inside.contains(p)) {
                result.unite(compute(p));
            } else {
                // Outside the subtree, ancestors are unchanged: memoised as they are.
                auto out = fresh.find(p);
                if (out == fresh.end()) {
                    const QList<Id> up = ancestors(p);
                    out = fresh.insert(p, QSet<Id>(up.cbegin(), up.cend()));
                }
                result.unite(*out);
            }
        }
        return *fresh.insert(n, result);
    };
    for (Id n : std::as_const(affected)) {
        const QSet<Id> now = compute(n);
        for (Id a : current.value(n))
            if (!now.contains(a))
                if (Status s = w.remove(L("TermTypes"), {a, n}); !s)
                    return s;
    }
    return {};
}

Status Model::closureRebuild(Writer &w, const QSet<Id> &changedChildren, QList<Id> *cycle)
{
    if (changedChildren.isEmpty())
        return {};
    // The whole classification graph, in memory: one query.
    QHash<Id, QList<Id>> parents, children;
    {
        QSqlQuery q = runQuery(
            m_db, L("SELECT p1.TermID, p2.TermID FROM Props p1 JOIN Props p2 ON p2.ID = p1.ID AND "
                    "p2.TermNo = 2 AND p2.Deleted = 0 JOIN Predicates pr ON pr.ID = p1.PredicateID "
                    "AND pr.TypeID = 2 AND pr.Deleted = 0 WHERE p1.TermNo = 1 AND p1.Deleted = 0"));
        while (q.next()) {
            const Id c = q.value(0).toLongLong(), p = q.value(1).toLongLong();
            parents[c].append(p);
            children[p].append(c);
        }
    }
    // Everything at or below a changed child.
    QList<Id> affected(changedChildren.cbegin(), changedChildren.cend());
    QSet<Id> seen = changedChildren;
    for (qsizetype i = 0; i < affected.size(); ++i)
        for (Id c : children.value(affected[i]))
            if (!seen.contains(c)) {
                seen.insert(c);
                affected << c;
            }
    // Ancestors by depth-first search with colours, so a cycle is found and named.
    QHash<Id, QList<Id>> anc;
    QHash<Id, int> state; // 1 on the stack, 2 done
    QList<Id> stack;
    std::function<Status(Id)> visit = [&](Id n) -> Status {
        state[n] = 1;
        stack << n;
        QSet<Id> set;
        for (Id p : parents.value(n)) {
            if (state.value(p) == 1) {
                QStringList names;
                for (qsizetype i = stack.indexOf(p); i < stack.size(); ++i) {
                    names << termName(stack[i]);
                    if (cycle)
                        *cycle << stack[i];
                }
                names << termName(p);
                if (cycle)
                    *cycle << p;
                return Error{tr("classification cycle: %1").arg(names.join(L(" это ")))};
            }
            if (state.value(p) == 0)
                if (Status s = visit(p); !s)
                    return s;
            set.insert(p);
            for (Id a : anc.value(p))
                set.insert(a);
        }
        anc.insert(n, QList<Id>(set.cbegin(), set.cend()));
        state[n] = 2;
        stack.removeLast();
        return {};
    };
    for (Id n : std::as_const(affected))
        if (state.value(n) == 0)
            if (Status s = visit(n); !s)
                return s;
    // Existing rows, to add only what is missing.
    QSet<QPair<Id, Id>> existing;
    {
        QSqlQuery q = runQuery(m_db, L("SELECT TermTypeID, TermID FROM TermTypes"));
        while (q.next())
            existing.insert({q.value(0).toLongLong(), q.value(1).toLongLong()});
    }
    // In key order: SQLite appends to the end of a B-tree much faster than it inserts at random.
    std::vector<std::pair<Id, Id>> rows;
    for (Id n : std::as_const(affected))
        for (Id a : anc.value(n))
            if (!existing.contains({a, n}))
                rows.emplace_back(a, n);
    std::sort(rows.begin(), rows.end());
    for (const auto &[a, n] : rows)
        if (Status s = w.insertRow(L("TermTypes"), {a, n}); !s)
            return s;
    return {};
}

} // namespace sema
