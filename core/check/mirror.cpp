// The mirror's indexes and the queries the checks ask of it.
#include "mirror.h"

#include "mirrorutil.h"

#include <QVarLengthArray>

#include <algorithm>
#include <map>

namespace sema::check {

using detail::removeOne;

namespace {

quint64 mix(quint64 x)
{
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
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

// The lowest-numbered, should two live terms be named Терм (term.duplicate-name).
std::optional<Id> Mirror::rootTerm() const
{
    const QList<Id> named = termsByName.value(QStringLiteral("Терм"));
    if (named.isEmpty())
        return std::nullopt;
    return *std::min_element(named.begin(), named.end());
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

QList<Id> Mirror::sameVolume(Id term, qsizetype few, qsizetype *total) const
{
    QList<Id> out;
    *total = 0;
    const Volume v = m_volume.value(term);
    if (v.size == 0 || !isLiveTerm(term))
        return out;
    const auto group = m_sameVolume.constFind(v.key());
    if (group == m_sameVolume.cend())
        return out;
    // A 64-bit key shared by two different volumes is not expected in any one
    // model; the names listed are still checked for exact equality.
    *total = group->size() - 1;
    for (Id other : *group) {
        if (out.size() == few)
            break;
        if (other != term && m_volume.value(other) == v)
            out << other;
    }
    return out;
}

void Mirror::groupVolumes(const QSet<quint64> *keys)
{
    const auto group = [this](quint64 key) {
        QList<Id> live;
        for (Id id : m_termsByVolume.value(key))
            if (isLiveTerm(id))
                live << id;
        if (live.size() < 2) {
            m_sameVolume.remove(key);
            return;
        }
        std::sort(live.begin(), live.end());
        m_sameVolume.insert(key, live);
    };
    if (keys) {
        for (quint64 key : *keys)
            group(key);
        return;
    }
    m_sameVolume.clear();
    for (auto it = m_termsByVolume.cbegin(); it != m_termsByVolume.cend(); ++it)
        if (it->size() > 1)
            group(it.key());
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
    indexPropKey(id, add, touched);
    indexPropTerms(id, add, touched);
}

// propsByKey only, so that a bulk load can build it beside the other prop indexes.
void Mirror::indexPropKey(Id id, bool add, Touched *touched)
{
    const PropView &v = props.constFind(id)->view; // const: two threads may read props
    if (!v.live)
        return;
    const PropKey key{v.predicateId, v.terms};
    auto peers = [&] {
        if (auto it = propsByKey.constFind(key); it != propsByKey.cend())
            for (Id peer : *it)
                touched->propPeers.insert(peer);
    };
    if (!m_bulk && !add)
        peers();
    if (add)
        propsByKey[key].append(id);
    else
        unindex(propsByKey, key, id);
    if (!m_bulk && add)
        peers();
}

void Mirror::indexPropTerms(Id id, bool add, Touched *touched)
{
    const PropView &v = props.constFind(id)->view; // const: two threads may read props
    if (!m_bulk)
        touched->predicatesOfProps.insert(v.predicateId);
    if (!v.live)
        return;
    if (!m_bulk && !v.terms.isEmpty())
        touched->states.insert({v.predicateId, v.terms.size() >= 2 ? v.terms[0] : 0});
    QVarLengthArray<Id, 8> distinct;
    for (Id t : v.terms)
        if (!distinct.contains(t))
            distinct.append(t);
    const bool edge = v.terms.size() == 2 && classificationPredicates.contains(v.predicateId);
    if (add) {
        propsByPredicate[v.predicateId].append(id);
        for (Id t : distinct)
            propsByTerm[t].append(id);
        if (edge) {
            parents[v.terms[0]].append(v.terms[1]);
            children[v.terms[1]].append(v.terms[0]);
        }
    } else {
        unindex(propsByPredicate, v.predicateId, id);
        for (Id t : distinct)
            unindex(propsByTerm, t, id);
        if (edge) {
            unindex(parents, v.terms[0], v.terms[1]);
            unindex(children, v.terms[1], v.terms[0]);
        }
    }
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

void Mirror::clearIndexes()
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
    for (auto it = predicates.cbegin(); it != predicates.cend(); ++it)
        if (it->present && it->live && it->typeId == int(PredicateType::Classification))
            classificationPredicates.insert(it.key());
    m_bulk = true;
}

// Reads and writes only the props and their indexes but propsByKey (and the
// volumes, which the other indexes add to only afterwards): it may run beside
// the reading of the other tables, and indexPropKeys() beside it once the
// views are made.
void Mirror::indexAllProps(const std::function<void()> &viewsMade)
{
    Touched all;
    for (auto it = props.begin(); it != props.end(); ++it) {
        it->view = viewOf(it->rows);
        all.props.insert(it.key());
    }
    if (viewsMade)
        viewsMade();
    propsByTerm.reserve(props.size() / 4);
    m_volume.reserve(props.size() / 4);
    for (Id id : all.props)
        indexPropTerms(id, true, &all);
}

void Mirror::indexPropKeys()
{
    propsByKey.reserve(props.size());
    for (auto it = props.cbegin(); it != props.cend(); ++it)
        indexPropKey(it.key(), true, nullptr);
}

void Mirror::indexTheRest()
{
    Touched all;
    for (auto it = terms.cbegin(); it != terms.cend(); ++it)
        all.terms.insert(it.key());
    for (auto it = predicates.cbegin(); it != predicates.cend(); ++it)
        all.predicates.insert(it.key());
    for (auto it = rules.cbegin(); it != rules.cend(); ++it)
        all.rules.insert(it.key());
    for (auto it = scripts.cbegin(); it != scripts.cend(); ++it)
        all.scripts.insert(it.key());
    for (auto it = tasks.cbegin(); it != tasks.cend(); ++it)
        all.tasks.insert(it.key());
    termsByName.reserve(terms.size());
    index(&all, true);
    m_bulk = false;
    // Volumes are summed in one pass, then bucketed.
    for (auto it = m_volume.cbegin(); it != m_volume.cend(); ++it)
        if (it->size > 0)
            m_termsByVolume[it->key()].append(it.key());
    groupVolumes(nullptr);
}

void Mirror::rebuildIndexes()
{
    clearIndexes();
    indexAllProps();
    indexPropKeys();
    indexTheRest();
}

} // namespace sema::check
