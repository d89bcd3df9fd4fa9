#include "mirror.h"

#include "store/changeset.h"
#include "store/database.h"
#include "store/schema.h"

#include <algorithm>

namespace sema::check {

namespace {

quint64 mix(quint64 x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

// Column positions of a table in the layout of schema::Table::columns.
struct Columns
{
    explicit Columns(const QString &table)
        : t(schema::table(table))
    {}
    int operator()(const char *name) const { return int(t.columns.indexOf(QLatin1String(name))); }
    const schema::Table &t;
};

bool isDeleted(const RowView &row, const Columns &c)
{
    return row.integer(c("Deleted")) != 0;
}

template<class Row> void insertOrRemove(QList<Row> &list, const Row &row, bool insert)
{
    if (insert)
        list.append(row);
    else if (qsizetype i = list.indexOf(row); i >= 0)
        list.removeAt(i);
}

void removeOne(QList<Id> &list, Id id)
{
    if (qsizetype i = list.indexOf(id); i >= 0)
        list.removeAt(i);
}

template<class Key> void unindex(QHash<Key, QList<Id>> &index, const Key &key, Id id)
{
    auto it = index.find(key);
    if (it == index.end())
        return;
    removeOne(*it, id);
    if (it->isEmpty())
        index.erase(it);
}

// The tables whose first key column is the ID of the element a row belongs to.
enum class Owner { Term, TermTypes, Predicate, Prop, Group, Rule, Script, Task, Service };

Owner ownerOf(const QString &table)
{
    static const QHash<QString, Owner> owners{
        {QStringLiteral("Terms"), Owner::Term},
        {QStringLiteral("TermTypes"), Owner::TermTypes},
        {QStringLiteral("Predicates"), Owner::Predicate},
        {QStringLiteral("PredicateTerms"), Owner::Predicate},
        {QStringLiteral("Props"), Owner::Prop},
        {QStringLiteral("Groups"), Owner::Group},
        {QStringLiteral("PropGroups"), Owner::Group},
        {QStringLiteral("Rules"), Owner::Rule},
        {QStringLiteral("RuleVariables"), Owner::Rule},
        {QStringLiteral("RuleStatements"), Owner::Rule},
        {QStringLiteral("Scripts"), Owner::Script},
        {QStringLiteral("ScriptActions"), Owner::Script},
        {QStringLiteral("ScriptActionTerms"), Owner::Script},
        {QStringLiteral("ScriptConditions"), Owner::Script},
        {QStringLiteral("Tasks"), Owner::Task},
        {QStringLiteral("TaskGroups"), Owner::Task},
        {QStringLiteral("TaskGoals"), Owner::Task},
    };
    return owners.value(table, Owner::Service);
}

std::optional<qint64> optionalInt(const RowView &row, int column)
{
    if (row.isNull(column))
        return std::nullopt;
    return row.integer(column);
}

PropView viewOf(const QList<PropRow> &rows)
{
    QList<const PropRow *> live;
    for (const PropRow &r : rows)
        if (r.live)
            live << &r;
    std::sort(live.begin(), live.end(), [](auto *a, auto *b) { return a->no < b->no; });
    PropView v;
    v.live = !live.isEmpty();
    if (v.live)
        v.predicateId = live.first()->predicateId;
    for (const PropRow *r : live)
        v.terms << r->termId;
    return v;
}

} // namespace

size_t qHash(const PropKey &key, size_t seed)
{
    return qHashMulti(seed, key.predicateId, key.terms);
}

QList<Id> PredicateRec::slotTerms() const
{
    QList<const SlotRow *> live;
    for (const SlotRow &s : slots)
        if (s.live)
            live << &s;
    std::sort(live.begin(), live.end(), [](auto *a, auto *b) { return a->no < b->no; });
    QList<Id> out;
    for (const SlotRow *s : live)
        out << s->termId;
    return out;
}

quint64 Mirror::Volume::key() const
{
    return mix(sum ^ mix(quint64(size)));
}

Result<Mirror> Mirror::read(const Database &db)
{
    Mirror m;
    for (const schema::Table &t : schema::tables()) {
        Status s = db.scanTable(t.name, [&](const RowView &row) { m.addRow(t.name, row, true, nullptr); });
        if (!s)
            return Error{s.error()};
    }
    // A paper file has no Groups table: every group it names exists and is live.
    if (!db.hasTable(QStringLiteral("Groups")))
        for (GroupRec &g : m.groups)
            g.present = g.live = true;
    m.rebuildIndexes();
    return m;
}

void Mirror::addRow(const QString &table, const RowView &row, bool insert, Touched *touched)
{
    const Columns c(table);
    const Id id = row.integer(0);
    auto header = [&](auto &hash, QSet<Id> *touchedSet) -> auto * {
        if (touchedSet)
            touchedSet->insert(id);
        auto &rec = hash[id];
        if (!insert) {
            rec.present = false;
            rec.live = false;
            return static_cast<std::remove_reference_t<decltype(rec)> *>(nullptr);
        }
        if (rec.present && !touched)
            duplicateKeys.append({table, id});
        rec.present = true;
        rec.live = !isDeleted(row, c);
        rec.name = row.text(c("Name"));
        rec.desc = row.text(c("Desc"));
        return &rec;
    };
    switch (ownerOf(table)) {
    case Owner::Service:
        if (table == QLatin1String("PredicateTypes"))
            predicateTypes.insert(id);
        else if (table == QLatin1String("RuleTypes"))
            ruleTypes.insert(id);
        return;
    case Owner::Term:
        header(terms, touched ? &touched->terms : nullptr);
        return;
    case Owner::TermTypes: {
        const Id term = row.integer(c("TermID"));
        if (touched)
            touched->termTypes.insert(term);
        if (isDeleted(row, c))
            return;
        QList<Id> &list = termTypes[term];
        if (insert)
            list.append(id);
        else
            removeOne(list, id);
        return;
    }
    case Owner::Predicate:
        if (table == QLatin1String("Predicates")) {
            if (auto *p = header(predicates, touched ? &touched->predicates : nullptr)) {
                p->typeId = row.integer(c("TypeID"));
                p->termCount = row.integer(c("TermCount"));
            }
        } else {
            if (touched)
                touched->predicates.insert(id);
            insertOrRemove(predicates[id].slots,
                           SlotRow{row.integer(c("TermNo")), row.integer(c("TermID")),
                                   !isDeleted(row, c)},
                           insert);
        }
        return;
    case Owner::Prop:
        if (touched)
            touched->props.insert(id);
        insertOrRemove(props[id].rows,
                       PropRow{row.integer(c("TermNo")), row.integer(c("PredicateID")),
                               row.integer(c("TermID")), !isDeleted(row, c)},
                       insert);
        return;
    case Owner::Group:
        if (table == QLatin1String("Groups")) {
            header(groups, touched ? &touched->groups : nullptr);
        } else {
            if (touched)
                touched->groups.insert(id);
            insertOrRemove(groups[id].members,
                           MemberRow{row.integer(c("PropID")), row.integer(c("PropValidity")),
                                     !isDeleted(row, c)},
                           insert);
        }
        return;
    case Owner::Rule:
        if (table == QLatin1String("Rules")) {
            if (auto *r = header(rules, touched ? &touched->rules : nullptr)) {
                r->typeId = row.integer(c("TypeID"));
                r->paramCount = row.integer(c("ParamCount"));
                r->threshold = optionalInt(row, c("Threshold"));
                r->probability = optionalInt(row, c("Probability"));
            }
        } else {
            if (touched)
                touched->rules.insert(id);
            RuleRec &r = rules[id];
            if (table == QLatin1String("RuleVariables"))
                insertOrRemove(r.vars,
                               VarRow{row.integer(c("VarNo")), row.integer(c("VarTermID")),
                                      row.text(c("VarName")), !isDeleted(row, c)},
                               insert);
            else
                insertOrRemove(r.statements,
                               StatementRow{row.integer(c("TypeID")), row.integer(c("PredicateNo")),
                                            row.integer(c("TermNo")), row.integer(c("PredicateID")),
                                            row.integer(c("VarOrTerm")) != 0,
                                            row.text(c("VarName")), row.integer(c("TermID")),
                                            !isDeleted(row, c)},
                               insert);
        }
        return;
    case Owner::Script:
        if (table == QLatin1String("Scripts")) {
            if (auto *s = header(scripts, touched ? &touched->scripts : nullptr))
                s->stepCount = row.integer(c("StepCount"));
        } else {
            if (touched)
                touched->scripts.insert(id);
            ScriptRec &s = scripts[id];
            if (table == QLatin1String("ScriptActions"))
                insertOrRemove(s.actions,
                               ActionRow{row.integer(c("StepNo")),
                                         row.integer(c("RuleOrScript")) != 0,
                                         row.integer(c("RuleOrScriptID")), !isDeleted(row, c)},
                               insert);
            else if (table == QLatin1String("ScriptActionTerms"))
                insertOrRemove(s.actionTerms,
                               ActionTermRow{row.integer(c("StepNo")), row.integer(c("TermNo")),
                                             row.integer(c("TermID")), !isDeleted(row, c)},
                               insert);
            else
                insertOrRemove(s.conditions,
                               ConditionRow{row.integer(c("StepNo")), row.integer(c("FactID")),
                                            row.integer(c("Contr")) != 0, row.integer(c("FactNo")),
                                            !isDeleted(row, c)},
                               insert);
        }
        return;
    case Owner::Task:
        if (table == QLatin1String("Tasks")) {
            header(tasks, touched ? &touched->tasks : nullptr);
        } else {
            if (touched)
                touched->tasks.insert(id);
            TaskRec &t = tasks[id];
            if (table == QLatin1String("TaskGroups"))
                insertOrRemove(t.groups,
                               TaskGroupRow{row.integer(c("Pos")), row.integer(c("GroupID")),
                                            !isDeleted(row, c)},
                               insert);
            else
                insertOrRemove(t.goals,
                               TaskGoalRow{row.integer(c("GoalNo")), row.integer(c("FactID")),
                                           !isDeleted(row, c)},
                               insert);
        }
        return;
    }
}

std::optional<Id> Mirror::rootTerm() const
{
    for (Id id : termsByName.value(QStringLiteral("Терм")))
        return id;
    return std::nullopt;
}

bool Mirror::isLiveTerm(Id id) const
{
    auto it = terms.constFind(id);
    return it != terms.cend() && it->present && it->live;
}

bool Mirror::isLivePredicate(Id id) const
{
    auto it = predicates.constFind(id);
    return it != predicates.cend() && it->present && it->live;
}

bool Mirror::isLiveProp(Id id) const
{
    auto it = props.constFind(id);
    return it != props.cend() && it->view.live;
}

bool Mirror::isLiveGroup(Id id) const
{
    auto it = groups.constFind(id);
    return it != groups.cend() && it->present && it->live;
}

const PropView *Mirror::propView(Id id) const
{
    auto it = props.constFind(id);
    return it == props.cend() ? nullptr : &it->view;
}

const QList<Id> &Mirror::ancestors(Id term) const
{
    auto it = m_ancestors.constFind(term);
    if (it != m_ancestors.cend())
        return *it;
    QSet<Id> seen;
    QList<Id> stack = parents.value(term);
    while (!stack.isEmpty()) {
        const Id t = stack.takeLast();
        if (seen.contains(t))
            continue;
        seen.insert(t);
        stack += parents.value(t);
    }
    QList<Id> sorted(seen.begin(), seen.end());
    std::sort(sorted.begin(), sorted.end());
    return *m_ancestors.insert(term, sorted);
}

bool Mirror::fits(Id term, Id type) const
{
    if (term == type)
        return true;
    const QList<Id> &a = ancestors(term);
    return std::binary_search(a.begin(), a.end(), type);
}

QSet<Id> Mirror::below(const QSet<Id> &from) const
{
    QSet<Id> seen;
    QList<Id> stack(from.begin(), from.end());
    while (!stack.isEmpty()) {
        const Id t = stack.takeLast();
        if (seen.contains(t))
            continue;
        seen.insert(t);
        stack += children.value(t);
    }
    return seen;
}

QList<Id> Mirror::sameVolume(Id term) const
{
    QList<Id> out;
    const Volume v = m_volume.value(term);
    if (v.size == 0 || !isLiveTerm(term))
        return out;
    for (Id other : m_termsByVolume.value(v.key()))
        if (other != term && isLiveTerm(other) && m_volume.value(other) == v)
            out << other;
    std::sort(out.begin(), out.end());
    return out;
}

// A volume is kept as two sums of independent hashes of its items and their
// count: equal volumes have equal sums, and unequal ones differ in 128 bits.
void Mirror::addVolume(Id term, quint64 item, int delta, Touched *touched)
{
    Volume &v = m_volume[term];
    if (!m_bulk && v.size > 0) {
        touched->volumePeers += QSet<Id>(m_termsByVolume.value(v.key()).cbegin(),
                                         m_termsByVolume.value(v.key()).cend());
        unindex(m_termsByVolume, v.key(), term);
    }
    if (!m_bulk)
        touched->volumeChanged.insert(term);
    const quint64 second = mix(item ^ 0xA5A5A5A5DEADBEEFull);
    v.sum += delta > 0 ? item : quint64(0) - item;
    v.sum2 += delta > 0 ? second : quint64(0) - second;
    v.size += delta;
    if (!m_bulk && v.size > 0) {
        QList<Id> &bucket = m_termsByVolume[v.key()];
        bucket.append(term);
        touched->volumePeers += QSet<Id>(bucket.cbegin(), bucket.cend());
    }
}

void Mirror::indexProp(Id id, bool add, Touched *touched)
{
    PropRec &rec = props[id];
    if (add)
        rec.view = viewOf(rec.rows);
    const PropView &v = rec.view;
    if (!m_bulk)
        touched->predicatesOfProps.insert(v.predicateId);
    if (!v.live)
        return;
    const PropKey key{v.predicateId, v.terms};
    QList<Id> distinct;
    for (Id t : v.terms)
        if (!distinct.contains(t))
            distinct << t;
    const bool edge = v.terms.size() == 2 && classificationPredicates.contains(v.predicateId);
    if (!m_bulk && !add)
        touched->propPeers += QSet<Id>(propsByKey.value(key).cbegin(), propsByKey.value(key).cend());
    if (add) {
        propsByKey[key].append(id);
        if (!m_bulk)
            touched->propPeers +=
                QSet<Id>(propsByKey.value(key).cbegin(), propsByKey.value(key).cend());
        propsByPredicate[v.predicateId].append(id);
        for (Id t : distinct)
            propsByTerm[t].append(id);
        if (edge) {
            parents[v.terms[0]].append(v.terms[1]);
            children[v.terms[1]].append(v.terms[0]);
        }
    } else {
        unindex(propsByKey, key, id);
        unindex(propsByPredicate, v.predicateId, id);
        for (Id t : distinct)
            unindex(propsByTerm, t, id);
        if (edge) {
            unindex(parents, v.terms[0], v.terms[1]);
            unindex(children, v.terms[1], v.terms[0]);
        }
    }
    if (touched) {
        for (Id t : distinct) {
            quint64 h = mix(quint64(v.predicateId));
            for (Id u : v.terms)
                h = mix(h ^ (u == t ? ~0ull : quint64(u)));
            addVolume(t, h, add ? 1 : -1, touched);
        }
        if (edge && !m_bulk) {
            touched->below.insert(v.terms[0]);
            touched->typeStatusChanged.insert(v.terms[1]);
        }
    }
}

void Mirror::indexPredicate(Id id, bool add, Touched *touched)
{
    const PredicateRec &p = predicates[id];
    if (!p.present || !p.live)
        return;
    if (add)
        predicatesByName[p.name].append(id);
    else
        unindex(predicatesByName, p.name, id);
    if (touched) {
        if (!m_bulk)
            touched->predicateNames.insert(p.name);
        const QList<Id> slots = p.slotTerms();
        for (qsizetype i = 0; i < slots.size(); ++i)
            addVolume(slots[i], mix(mix(quint64(id) ^ 0x5107ull) ^ quint64(i)), add ? 1 : -1,
                      touched);
    }
}

// Adds (add) or removes the index entries of the touched elements.
void Mirror::index(Touched *t, bool add)
{
    auto names = [&](auto &hash, QHash<QString, QList<Id>> &byName, const QSet<Id> &ids,
                     QSet<QString> *touchedNames) {
        for (Id id : ids) {
            const auto &rec = hash[id];
            if (!rec.present || !rec.live)
                continue;
            if (touchedNames && !m_bulk)
                touchedNames->insert(rec.name);
            if (add)
                byName[rec.name].append(id);
            else
                unindex(byName, rec.name, id);
        }
    };
    names(terms, termsByName, t->terms, &t->termNames);
    names(rules, rulesByName, t->rules, nullptr);
    names(scripts, scriptsByName, t->scripts, nullptr);
    for (Id id : t->predicates)
        indexPredicate(id, add, t);
    for (Id id : t->props)
        indexProp(id, add, t);
    for (Id g : t->groups)
        for (const MemberRow &m : groups[g].members)
            if (m.live) {
                if (!m_bulk)
                    t->memberProps.insert(m.propId);
                const QPair<Id, qint64> membership{g, m.validity};
                auto &list = membershipsOfProp[m.propId];
                if (add) {
                    list.append(membership);
                } else {
                    list.removeOne(membership);
                    if (list.isEmpty())
                        membershipsOfProp.remove(m.propId);
                }
            }
    auto named = [&](Id prop) {
        if (!m_bulk)
            t->namedProps.insert(prop);
        int &n = namedBy[prop];
        n += add ? 1 : -1;
        if (n == 0)
            namedBy.remove(prop);
    };
    for (Id s : t->scripts)
        if (const ScriptRec &r = scripts[s]; r.present && r.live)
            for (const ConditionRow &c : r.conditions)
                if (c.live)
                    named(c.factId);
    for (Id k : t->tasks)
        if (const TaskRec &r = tasks[k]; r.present && r.live)
            for (const TaskGoalRow &g : r.goals)
                if (g.live)
                    named(g.factId);
}

Touched Mirror::apply(const ChangeSet &changes, bool forward)
{
    Touched t;
    // First the keys: which elements the journal touches.
    for (const RowChange &rc : changes.rows) {
        Touched scratch;
        for (const QVariantList *row : {&rc.before, &rc.after})
            if (!row->isEmpty()) {
                Mirror probe;
                probe.addRow(rc.table->name, VariantRow(*row), true, &scratch);
            }
        t.terms += scratch.terms;
        t.termTypes += scratch.termTypes;
        t.predicates += scratch.predicates;
        t.props += scratch.props;
        t.groups += scratch.groups;
        t.rules += scratch.rules;
        t.scripts += scratch.scripts;
        t.tasks += scratch.tasks;
    }
    QSet<Id> below0;
    for (Id id : t.props)
        if (const PropView &v = props[id].view;
            v.live && v.terms.size() == 2 && classificationPredicates.contains(v.predicateId))
            below0.insert(v.terms[0]);
    below0 = below(below0);

    QHash<Id, bool> wasLive;
    for (Id id : t.terms)
        wasLive.insert(id, isLiveTerm(id));
    index(&t, false);
    for (const RowChange &rc : changes.rows) {
        const QVariantList &gone = forward ? rc.before : rc.after;
        const QVariantList &come = forward ? rc.after : rc.before;
        if (!gone.isEmpty())
            addRow(rc.table->name, VariantRow(gone), false, &t);
        if (!come.isEmpty())
            addRow(rc.table->name, VariantRow(come), true, &t);
    }
    // A change of which predicates classify changes every edge: rebuild.
    bool classificationChanged = false;
    for (Id id : t.predicates) {
        const PredicateRec &p = predicates[id];
        const bool now = p.present && p.live && p.typeId == int(PredicateType::Classification);
        if (now != classificationPredicates.contains(id))
            classificationChanged = true;
    }
    if (classificationChanged) {
        rebuildIndexes();
        t.everything = true;
        return t;
    }
    index(&t, true);
    for (auto it = wasLive.cbegin(); it != wasLive.cend(); ++it)
        if (it.value() != isLiveTerm(it.key()))
            t.termLiveness.insert(it.key());
    t.below = below(t.below) + below0;
    for (Id id : t.below)
        m_ancestors.remove(id);
    return t;
}

void Mirror::rebuildIndexes()
{
    termsByName.clear();
    predicatesByName.clear();
    rulesByName.clear();
    scriptsByName.clear();
    propsByKey.clear();
    propsByTerm.clear();
    propsByPredicate.clear();
    membershipsOfProp.clear();
    namedBy.clear();
    classificationPredicates.clear();
    parents.clear();
    children.clear();
    m_volume.clear();
    m_termsByVolume.clear();
    m_ancestors.clear();

    Touched all;
    for (auto it = terms.cbegin(); it != terms.cend(); ++it)
        all.terms.insert(it.key());
    for (auto it = predicates.cbegin(); it != predicates.cend(); ++it) {
        all.predicates.insert(it.key());
        if (it->present && it->live && it->typeId == int(PredicateType::Classification))
            classificationPredicates.insert(it.key());
    }
    for (auto it = props.cbegin(); it != props.cend(); ++it)
        all.props.insert(it.key());
    for (auto it = groups.cbegin(); it != groups.cend(); ++it)
        all.groups.insert(it.key());
    for (auto it = rules.cbegin(); it != rules.cend(); ++it)
        all.rules.insert(it.key());
    for (auto it = scripts.cbegin(); it != scripts.cend(); ++it)
        all.scripts.insert(it.key());
    for (auto it = tasks.cbegin(); it != tasks.cend(); ++it)
        all.tasks.insert(it.key());
    // Volumes are summed in one pass, then bucketed.
    m_bulk = true;
    index(&all, true);
    m_bulk = false;
    for (auto it = m_volume.cbegin(); it != m_volume.cend(); ++it)
        if (it->size > 0)
            m_termsByVolume[it->key()].append(it.key());
}

} // namespace sema::check
