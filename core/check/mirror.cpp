#include "mirror.h"

#include "store/changeset.h"
#include "store/database.h"
#include "store/schema.h"

#include <QElapsedTimer>
#include <QVarLengthArray>

#include <algorithm>
#include <map>

namespace sema::check {

// The tables the mirror reads, and where their columns are in the layout of
// schema::Table::columns: looked up once, not per row.
enum class Tab {
    Terms, TermTypes, PredicateTypes, Predicates, PredicateTerms, Props, Groups, PropGroups,
    RuleTypes, Rules, RuleVariables, RuleStatements, Scripts, ScriptActions, ScriptActionTerms,
    ScriptConditions, Tasks, TaskGroups, TaskGoals, Other
};

struct Columns
{
    Tab tab = Tab::Other;
    QString table;
    int deleted, name, desc, typeId, termCount, termNo, termId, predicateId, propId, validity,
        paramCount, threshold, probability, varNo, varTermId, varName, predicateNo, varOrTerm,
        stepCount, stepNo, ruleOrScript, ruleOrScriptId, factId, contr, factNo, pos, groupId, goalNo;
};

const Columns &columnsOf(const QString &table)
{
    static const QHash<QString, Columns> all = [] {
        const char *names[] = {"Terms", "TermTypes", "PredicateTypes", "Predicates",
                               "PredicateTerms", "Props", "Groups", "PropGroups", "RuleTypes",
                               "Rules", "RuleVariables", "RuleStatements", "Scripts",
                               "ScriptActions", "ScriptActionTerms", "ScriptConditions", "Tasks",
                               "TaskGroups", "TaskGoals"};
        QHash<QString, Columns> h;
        for (const schema::Table &t : schema::tables()) {
            auto at = [&](const char *c) { return int(t.columns.indexOf(QLatin1String(c))); };
            Columns c{Tab::Other, t.name, at("Deleted"), at("Name"), at("Desc"), at("TypeID"),
                      at("TermCount"), at("TermNo"), at("TermID"), at("PredicateID"),
                      at("PropID"), at("PropValidity"), at("ParamCount"), at("Threshold"),
                      at("Probability"), at("VarNo"), at("VarTermID"), at("VarName"),
                      at("PredicateNo"), at("VarOrTerm"), at("StepCount"), at("StepNo"),
                      at("RuleOrScript"), at("RuleOrScriptID"), at("FactID"), at("Contr"),
                      at("FactNo"), at("Pos"), at("GroupID"), at("GoalNo")};
            for (int i = 0; i < int(std::size(names)); ++i)
                if (t.name == QLatin1String(names[i]))
                    c.tab = Tab(i);
            h.insert(t.name, c);
        }
        return h;
    }();
    static const Columns none{};
    auto it = all.constFind(table);
    return it == all.cend() ? none : *it;
}

namespace {

quint64 mix(quint64 x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

bool isDeleted(const RowView &row, const Columns &c)
{
    return c.deleted >= 0 && row.integer(c.deleted) != 0;
}

template<class List, class Row> void insertOrRemove(List &list, const Row &row, bool insert)
{
    if (insert)
        list.append(row);
    else if (qsizetype i = list.indexOf(row); i >= 0)
        list.erase(list.begin() + i);
}

template<class List> void removeOne(List &list, Id id)
{
    if (qsizetype i = list.indexOf(id); i >= 0)
        list.erase(list.begin() + i);
}

template<class Key, class List> void unindex(QHash<Key, List> &index, const Key &key, Id id)
{
    auto it = index.find(key);
    if (it == index.end())
        return;
    removeOne(*it, id);
    if (it->isEmpty())
        index.erase(it);
}

std::optional<qint64> optionalInt(const RowView &row, int column)
{
    if (row.isNull(column))
        return std::nullopt;
    return row.integer(column);
}

PropView viewOf(const PropRows &rows)
{
    QVarLengthArray<const PropRow *, 8> live;
    for (const PropRow &r : rows)
        if (r.live)
            live.append(&r);
    std::stable_sort(live.begin(), live.end(), [](auto *a, auto *b) { return a->no < b->no; });
    PropView v;
    v.terms.reserve(live.size());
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

namespace {

QList<Id> slotTermsOf(const QList<SlotRow> &slots)
{
    QList<Id> out;
    for (const SlotRow *s : liveInOrder(slots, &SlotRow::no))
        out << s->termId;
    return out;
}

} // namespace

quint64 Mirror::Volume::key() const
{
    return mix(sum ^ mix(quint64(size)));
}

Result<Mirror> Mirror::read(const Database &db)
{
    Mirror m;
    std::vector<std::pair<Id, Id>> termTypeRows; // (TermID, TermTypeID)
    std::vector<std::pair<Id, PropRow>> propRows;
    for (const schema::Table &t : schema::tables()) {
        const Columns &c = columnsOf(t.name);
        // A file without the schema's keys may repeat one; the element tables
        // report it themselves (numbering checks), these only here.
        const bool keyless = db.flavour() == Database::Flavour::Paper &&
                             (c.tab == Tab::TermTypes || c.tab == Tab::ScriptActionTerms ||
                              c.tab == Tab::ScriptConditions || c.tab == Tab::TaskGroups ||
                              c.tab == Tab::TaskGoals);
        QSet<QString> keys;
        QElapsedTimer tableTimer;
        tableTimer.start();
        Status s = db.scanTable(t.name, [&](const RowView &row) {
            if (keyless) {
                QStringList key;
                for (qsizetype i = 0; i < t.keys.size(); ++i)
                    key << QString::number(row.integer(int(i)));
                const QString text = key.join(QStringLiteral(", "));
                if (keys.contains(text))
                    m.duplicateKeys.append({t.name, text});
                keys.insert(text);
            }
            // The two big tables go to flat arrays first, then into the hashes at
            // their final size: no rehashing, no list regrowing.
            if (c.tab == Tab::TermTypes) {
                if (!isDeleted(row, c))
                    termTypeRows.push_back({row.integer(c.termId), row.integer(0)});
            } else if (c.tab == Tab::Props) {
                propRows.push_back({row.integer(0), PropRow{row.integer(c.termNo),
                                                            row.integer(c.predicateId),
                                                            row.integer(c.termId),
                                                            !isDeleted(row, c)}});
            } else {
                m.addRow(c, row, true, nullptr);
            }
        });
        if (!s)
            return Error{s.error()};
        if (qEnvironmentVariableIsSet("SEMA_PROFILE") && tableTimer.elapsed() > 20)
            qInfo("check: read %s %lld ms", qPrintable(t.name), tableTimer.elapsed());
    }
    QElapsedTimer timer;
    timer.start();
    std::sort(termTypeRows.begin(), termTypeRows.end());
    for (size_t i = 0, j = 0; i < termTypeRows.size(); i = j) {
        while (j < termTypeRows.size() && termTypeRows[j].first == termTypeRows[i].first)
            ++j;
        QList<Id> &ancestors = m.termTypes[termTypeRows[i].first];
        ancestors.reserve(qsizetype(j - i));
        for (size_t k = i; k < j; ++k)
            ancestors << termTypeRows[k].second;
    }
    // A Sema file yields Props in key order; a paper file in any.
    auto byId = [](const auto &a, const auto &b) { return a.first < b.first; };
    if (!std::is_sorted(propRows.begin(), propRows.end(), byId))
        std::stable_sort(propRows.begin(), propRows.end(), byId);
    m.props.reserve(qsizetype(propRows.size() / 2 + 1));
    for (size_t i = 0, j = 0; i < propRows.size(); i = j) {
        while (j < propRows.size() && propRows[j].first == propRows[i].first)
            ++j;
        PropRows &rows = m.props[propRows[i].first].rows;
        for (size_t k = i; k < j; ++k)
            rows << propRows[k].second;
    }
    if (qEnvironmentVariableIsSet("SEMA_PROFILE"))
        qInfo("check: rows to records %lld ms", timer.elapsed());
    // A paper file has no Groups table: every group it names exists and is live.
    if (!db.hasTable(QStringLiteral("Groups")))
        for (GroupRec &g : m.groups)
            g.present = g.live = true;
    m.rebuildIndexes();
    if (qEnvironmentVariableIsSet("SEMA_PROFILE"))
        qInfo("check: indexes %lld ms", timer.elapsed());
    return m;
}

void Mirror::addRow(const Columns &c, const RowView &row, bool insert, Touched *touched)
{
    const Id id = row.integer(0);
    const bool live = !isDeleted(row, c);
    auto header = [&](auto &hash, QSet<Id> *touchedSet) -> auto * {
        if (touchedSet)
            touchedSet->insert(id);
        auto &rec = hash[id];
        using Rec = std::remove_reference_t<decltype(rec)>;
        if (!insert) {
            rec.present = false;
            rec.live = false;
            return static_cast<Rec *>(nullptr);
        }
        if (rec.present && !touched)
            duplicateKeys.append({c.table, QString::number(id)});
        rec.present = true;
        rec.live = live;
        rec.name = row.text(c.name);
        rec.desc = row.text(c.desc);
        return &rec;
    };
    auto mark = [&](QSet<Id> Touched::*set) {
        if (touched)
            (touched->*set).insert(id);
    };
    switch (c.tab) {
    case Tab::Other:
        return;
    case Tab::PredicateTypes:
        predicateTypes.insert(id);
        return;
    case Tab::RuleTypes:
        ruleTypes.insert(id);
        return;
    case Tab::Terms:
        header(terms, touched ? &touched->terms : nullptr);
        return;
    case Tab::TermTypes: {
        const Id term = row.integer(c.termId);
        if (touched)
            touched->termTypes.insert(term);
        if (!live)
            return;
        QList<Id> &list = termTypes[term];
        if (insert)
            list.append(id);
        else
            removeOne(list, id);
        return;
    }
    case Tab::Predicates:
        if (auto *p = header(predicates, touched ? &touched->predicates : nullptr)) {
            p->typeId = row.integer(c.typeId);
            p->termCount = row.integer(c.termCount);
        }
        return;
    case Tab::PredicateTerms:
        mark(&Touched::predicates);
        insertOrRemove(predicates[id].slots,
                       SlotRow{row.integer(c.termNo), row.integer(c.termId), live}, insert);
        return;
    case Tab::Props:
        mark(&Touched::props);
        insertOrRemove(props[id].rows,
                       PropRow{row.integer(c.termNo), row.integer(c.predicateId),
                               row.integer(c.termId), live},
                       insert);
        return;
    case Tab::Groups:
        header(groups, touched ? &touched->groups : nullptr);
        return;
    case Tab::PropGroups: {
        const Id prop = row.integer(c.propId);
        groups[id]; // a paper file knows its groups only from here
        if (touched) {
            touched->memberships.insert({id, prop});
            touched->memberProps.insert(prop);
        }
        insertOrRemove(memberships[prop], MemberRow{id, row.integer(c.validity), live}, insert);
        return;
    }
    case Tab::Rules:
        if (auto *r = header(rules, touched ? &touched->rules : nullptr)) {
            r->typeId = row.integer(c.typeId);
            r->paramCount = row.integer(c.paramCount);
            r->threshold = optionalInt(row, c.threshold);
            r->probability = optionalInt(row, c.probability);
        }
        return;
    case Tab::RuleVariables:
        mark(&Touched::rules);
        insertOrRemove(rules[id].vars,
                       VarRow{row.integer(c.varNo), row.integer(c.varTermId), row.text(c.varName),
                              live},
                       insert);
        return;
    case Tab::RuleStatements:
        mark(&Touched::rules);
        insertOrRemove(rules[id].statements,
                       StatementRow{row.integer(c.typeId), row.integer(c.predicateNo),
                                    row.integer(c.termNo), row.integer(c.predicateId),
                                    row.integer(c.varOrTerm) != 0, row.text(c.varName),
                                    row.integer(c.termId), live},
                       insert);
        return;
    case Tab::Scripts:
        if (auto *s = header(scripts, touched ? &touched->scripts : nullptr))
            s->stepCount = row.integer(c.stepCount);
        return;
    case Tab::ScriptActions:
        mark(&Touched::scripts);
        insertOrRemove(scripts[id].actions,
                       ActionRow{row.integer(c.stepNo), row.integer(c.ruleOrScript) != 0,
                                 row.integer(c.ruleOrScriptId), live},
                       insert);
        return;
    case Tab::ScriptActionTerms:
        mark(&Touched::scripts);
        insertOrRemove(scripts[id].actionTerms,
                       ActionTermRow{row.integer(c.stepNo), row.integer(c.termNo),
                                     row.integer(c.termId), live},
                       insert);
        return;
    case Tab::ScriptConditions:
        mark(&Touched::scripts);
        insertOrRemove(scripts[id].conditions,
                       ConditionRow{row.integer(c.stepNo), row.integer(c.factId),
                                    row.integer(c.contr) != 0, row.integer(c.factNo), live},
                       insert);
        return;
    case Tab::Tasks:
        header(tasks, touched ? &touched->tasks : nullptr);
        return;
    case Tab::TaskGroups:
        mark(&Touched::tasks);
        insertOrRemove(tasks[id].groups, TaskGroupRow{row.integer(c.pos), row.integer(c.groupId), live},
                       insert);
        return;
    case Tab::TaskGoals:
        mark(&Touched::tasks);
        insertOrRemove(tasks[id].goals, TaskGoalRow{row.integer(c.goalNo), row.integer(c.factId), live},
                       insert);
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

// Memoised: a term's ancestors are its parents' and theirs. A term reached
// again while its own ancestors are being collected is on a cycle; the term
// that found it collects by a plain walk instead, which a cycle cannot fool.
const QList<Id> &Mirror::ancestors(Id term) const
{
    static const QList<Id> none;
    if (auto it = m_ancestors.find(term); it != m_ancestors.end())
        return it->second;
    if (!parents.contains(term))
        return none; // not memoised: a term with no superclass costs nothing to ask about
    const QList<Id> direct = parents.value(term);
    QList<Id> all;
    bool cycle = false;
    m_collecting.insert(term);
    for (Id p : direct) {
        if (m_collecting.contains(p)) {
            cycle = true;
            break;
        }
        all << p;
        all += ancestors(p);
    }
    m_collecting.remove(term);
    if (cycle) {
        QSet<Id> seen;
        QList<Id> stack = direct;
        while (!stack.isEmpty()) {
            const Id t = stack.takeLast();
            if (seen.contains(t))
                continue;
            seen.insert(t);
            stack += parents.value(t);
        }
        all = QList<Id>(seen.begin(), seen.end());
    }
    std::sort(all.begin(), all.end());
    all.erase(std::unique(all.begin(), all.end()), all.end());
    return m_ancestors.emplace(term, std::move(all)).first->second;
}

void Mirror::memoiseAncestors() const
{
    for (auto it = parents.cbegin(); it != parents.cend(); ++it)
        ancestors(it.key());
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
        for (Id peer : m_termsByVolume.value(v.key()))
            touched->volumePeers.insert(peer);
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
    if (!m_bulk && !v.terms.isEmpty())
        touched->states.insert({v.predicateId, v.terms[0]});
    const PropKey key{v.predicateId, v.terms};
    QVarLengthArray<Id, 8> distinct;
    for (Id t : v.terms)
        if (!distinct.contains(t))
            distinct.append(t);
    const bool edge = v.terms.size() == 2 && classificationPredicates.contains(v.predicateId);
    auto peers = [&] {
        if (auto it = propsByKey.constFind(key); it != propsByKey.cend())
            for (Id peer : *it)
                touched->propPeers.insert(peer);
    };
    if (!m_bulk && !add)
        peers();
    if (add) {
        propsByKey[key].append(id);
        if (!m_bulk)
            peers();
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
    PredicateRec &p = predicates[id];
    if (add)
        p.slotList = slotTermsOf(p.slots);
    if (!p.present || !p.live)
        return;
    if (add)
        predicatesByName[p.name].append(id);
    else
        unindex(predicatesByName, p.name, id);
    if (touched) {
        if (!m_bulk)
            touched->predicateNames.insert(p.name);
        const QList<Id> &slots = p.slotList;
        for (qsizetype i = 0; i < slots.size(); ++i)
            addVolume(slots[i], mix(mix(quint64(id) ^ 0x5107ull) ^ quint64(i)), add ? 1 : -1,
                      touched);
    }
}

void Mirror::deriveRule(Id id)
{
    RuleRec &r = rules[id];
    std::map<std::pair<qint64, qint64>, RuleStatement> byKey;
    for (const StatementRow &row : r.statements) {
        if (!row.live)
            continue;
        RuleStatement &st = byKey[{row.section, row.predicateNo}];
        st.section = row.section;
        st.no = row.predicateNo;
        st.predicateId = row.predicateId;
        st.args << row;
    }
    r.grouped.clear();
    for (auto &[key, st] : byKey) {
        std::stable_sort(st.args.begin(), st.args.end(),
                         [](const auto &a, const auto &b) { return a.termNo < b.termNo; });
        r.grouped << st;
    }
    r.types.clear();
    for (const VarRow &v : r.vars)
        if (v.live && !v.name.isEmpty())
            r.types.insert(v.name, v.termId);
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
    if (add)
        for (Id id : t->rules)
            deriveRule(id);
    names(rules, rulesByName, t->rules, nullptr);
    names(scripts, scriptsByName, t->scripts, nullptr);
    for (Id id : t->predicates)
        indexPredicate(id, add, t);
    for (Id id : t->props)
        indexProp(id, add, t);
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
                probe.addRow(columnsOf(rc.table->name), VariantRow(*row), true, &scratch);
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
            addRow(columnsOf(rc.table->name), VariantRow(gone), false, &t);
        if (!come.isEmpty())
            addRow(columnsOf(rc.table->name), VariantRow(come), true, &t);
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
        m_ancestors.erase(id);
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
    propsByKey.reserve(props.size());
    propsByPredicate.reserve(predicates.size());
    propsByTerm.reserve(terms.size());
    termsByName.reserve(terms.size());
    m_volume.reserve(terms.size());
    // Volumes are summed in one pass, then bucketed.
    m_bulk = true;
    index(&all, true);
    m_bulk = false;
    for (auto it = m_volume.cbegin(); it != m_volume.cend(); ++it)
        if (it->size > 0)
            m_termsByVolume[it->key()].append(it.key());
}

} // namespace sema::check
