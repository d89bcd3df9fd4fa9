#pragma once

#include "model/types.h"
#include "store/rowview.h"
#include "util/result.h"

#include <QHash>
#include <QList>
#include <QSet>
#include <QString>
#include <QVarLengthArray>

#include <algorithm>
#include <functional>
#include <optional>
#include <unordered_map>
#include <vector>

namespace sema {

class Database;
struct ChangeSet;

namespace check {

// The checker's in-memory copy of a model's tables: every row as the file has
// it (deleted rows, gaps, duplicates and rows pointing nowhere included, which
// the Model's reads would hide), plus the indexes the checks look things up
// in. Read once from the file; after an edit, updated from the edit's
// journal instead of being read again.
struct TermRec
{
    bool present = false; // a Terms row exists (false: only referenced)
    QString name, desc;
    bool live = false;
};

struct SlotRow
{
    qint64 no = 0;
    Id termId = 0;
    bool live = true;
    friend bool operator==(const SlotRow &, const SlotRow &) = default;
};

struct PredicateRec
{
    bool present = false;
    QString name, desc;
    qint64 typeId = 0, termCount = 0;
    bool live = false;
    QList<SlotRow> slots;
    QList<Id> slotList; // the terms of the live slots in TermNo order (derived from slots)
};

struct PropRow
{
    qint64 no = 0;
    Id predicateId = 0, termId = 0;
    bool live = true;
    friend bool operator==(const PropRow &, const PropRow &) = default;
};

// A prop as the checks see it: its live rows in TermNo order.
struct PropView
{
    bool live = false;
    Id predicateId = 0;
    QList<Id> terms;
    friend bool operator==(const PropView &, const PropView &) = default;
};

// Most props have two or three rows, most props one membership: kept inline.
using PropRows = QVarLengthArray<PropRow, 3>;

struct PropRec
{
    PropRows rows;
    PropView view; // derived from rows
};

// A PropGroups row, kept under its prop.
struct MemberRow
{
    Id groupId = 0;
    qint64 validity = 0;
    bool live = true;
    friend bool operator==(const MemberRow &, const MemberRow &) = default;
};

using MemberRows = QVarLengthArray<MemberRow, 1>;

struct GroupRec
{
    bool present = false; // a Groups row exists (paper files have no Groups table)
    QString name, desc;
    bool live = false;
};

struct VarRow
{
    qint64 no = 0;
    Id termId = 0;
    QString name;
    bool live = true;
    friend bool operator==(const VarRow &, const VarRow &) = default;
};

struct StatementRow
{
    qint64 section = 0, predicateNo = 0, termNo = 0;
    Id predicateId = 0;
    bool isVar = false;
    QString varName;
    Id termId = 0;
    bool live = true;
    friend bool operator==(const StatementRow &, const StatementRow &) = default;
};

// A rule statement: its live rows (one per slot) in TermNo order.
struct RuleStatement
{
    qint64 section = 0, no = 0; // section: RuleStatements.TypeID; no: PredicateNo
    Id predicateId = 0;
    QList<StatementRow> args;
};

struct RuleRec
{
    bool present = false;
    QString name, desc;
    qint64 typeId = 0, paramCount = 0;
    std::optional<qint64> threshold, probability;
    bool live = false;
    QList<VarRow> vars;
    QList<StatementRow> statements;
    // Derived from the rows: the statements by section and PredicateNo, and the
    // parameters' types by variable name.
    QList<RuleStatement> grouped;
    QHash<QString, Id> types;
};

struct ActionRow
{
    qint64 stepNo = 0;
    bool isScript = false;
    Id id = 0;
    bool live = true;
    friend bool operator==(const ActionRow &, const ActionRow &) = default;
};

struct ActionTermRow
{
    qint64 stepNo = 0, termNo = 0;
    Id termId = 0;
    bool live = true;
    friend bool operator==(const ActionTermRow &, const ActionTermRow &) = default;
};

struct ConditionRow
{
    qint64 stepNo = 0;
    Id factId = 0;
    bool control = false;
    qint64 factNo = 0;
    bool live = true;
    friend bool operator==(const ConditionRow &, const ConditionRow &) = default;
};

struct ScriptRec
{
    bool present = false;
    QString name, desc;
    qint64 stepCount = 0;
    bool live = false;
    QList<ActionRow> actions;
    QList<ActionTermRow> actionTerms;
    QList<ConditionRow> conditions;
};

struct TaskGroupRow
{
    qint64 pos = 0;
    Id groupId = 0;
    bool live = true;
    friend bool operator==(const TaskGroupRow &, const TaskGroupRow &) = default;
};

struct TaskGoalRow
{
    qint64 goalNo = 0;
    Id factId = 0;
    bool live = true;
    friend bool operator==(const TaskGoalRow &, const TaskGoalRow &) = default;
};

struct TaskRec
{
    bool present = false;
    QString name, desc;
    bool live = false;
    QList<TaskGroupRow> groups;
    QList<TaskGoalRow> goals;
};

// The live rows of a list, in the order of one of their number fields.
template<class Row> QList<const Row *> liveInOrder(const QList<Row> &rows, qint64 Row::*no)
{
    QList<const Row *> live;
    for (const Row &r : rows)
        if (r.live)
            live << &r;
    std::stable_sort(live.begin(), live.end(),
                     [no](const Row *a, const Row *b) { return a->*no < b->*no; });
    return live;
}

struct PropKey
{
    Id predicateId = 0;
    QList<Id> terms;
    friend bool operator==(const PropKey &, const PropKey &) = default;
};
size_t qHash(const PropKey &key, size_t seed = 0);

// A table row whose key repeats an earlier row's (possible only in a file
// without the schema's keys).
struct DuplicateKey
{
    QString table;
    QString key; // "17", or "10, 11" for a key of two columns
};

struct Columns;

// What an update touched, for the checker to work out what to re-check.
struct Touched
{
    QSet<Id> terms, termTypes, predicates, props, groups, rules, scripts, tasks;
    QSet<QString> termNames, predicateNames; // before and after
    QSet<Id> volumeChanged;                  // terms whose volume changed
    QSet<Id> volumePeers;            // terms that shared a volume with them, before or after
    QSet<Id> propPeers;              // props with the same predicate and terms, before or after
    QSet<Id> below;                  // terms whose classification changed, and all below them
    QSet<Id> typeStatusChanged;      // parents of changed classification edges (a first
                                     // subclass gained or a last one lost, maybe)
    QSet<Id> predicatesOfProps;      // predicates of the touched props, before and after
    QSet<QPair<Id, Id>> memberships; // (group, prop) of the touched PropGroups rows
    QSet<Id> memberProps;            // their props
    QSet<QPair<Id, Id>> states; // (predicate, slot-1 term) of the touched props, before and after
    QSet<Id> namedProps;        // props the touched scripts and tasks name
    QSet<Id> termLiveness;      // terms that appeared, disappeared, were deleted or restored
    bool everything = false;    // the classification predicates changed: re-check all
};

class Mirror final
{
public:
    // Reads every table of the model.
    // progress(percent of the read) is called now and then on this thread; when
    // it returns false the read stops and returns an empty error (cancelled).
    static Result<Mirror> read(const Database &db, const std::function<bool(int)> &progress = {});

    // Applies an edit's journal (forward = as done; backward = as undone).
    Touched apply(const ChangeSet &changes, bool forward);

    // --- the tables ---
    QHash<Id, TermRec> terms;
    QHash<Id, QList<Id>> termTypes; // TermID -> TermTypeIDs of its live TermTypes rows
    QSet<qint64> predicateTypes, ruleTypes;
    QHash<Id, PredicateRec> predicates;
    QHash<Id, PropRec> props;
    QHash<Id, GroupRec> groups;
    QHash<Id, RuleRec> rules;
    QHash<Id, ScriptRec> scripts;
    QHash<Id, TaskRec> tasks;
    QList<DuplicateKey> duplicateKeys;

    // --- indexes over live rows ---
    QHash<QString, QList<Id>> termsByName, predicatesByName, rulesByName, scriptsByName;
    QHash<PropKey, QVarLengthArray<Id, 1>> propsByKey;
    QHash<Id, QList<Id>> propsByTerm;      // each live prop once per distinct term in it
    QHash<Id, QList<Id>> propsByPredicate; // live props
    QHash<Id, MemberRows> memberships;     // PropGroups by prop
    QHash<Id, int>
        namedBy; // prop -> how many conditions and goals of live scripts and tasks name it
    QSet<Id> classificationPredicates;      // live predicates of type Классификация
    QHash<Id, QList<Id>> parents, children; // classification edges of live props

    // Memo of detail::stateFact, (group, predicate, object) -> the first fact;
    // cleared by every update. Only the thread that checks memberships uses it.
    struct StateKey
    {
        Id group = 0, predicate = 0, object = 0;
        friend bool operator==(const StateKey &, const StateKey &) = default;
        friend size_t qHash(const StateKey &k, size_t seed = 0)
        {
            return qHashMulti(seed, k.group, k.predicate, k.object);
        }
    };
    mutable QHash<StateKey, std::optional<Id>> stateFacts;

    std::optional<Id> rootTerm() const; // the live term named Терм
    bool isLiveTerm(Id id) const;
    bool isLivePredicate(Id id) const;
    bool isLiveProp(Id id) const;
    bool isLiveGroup(Id id) const;
    const PropView *propView(Id id) const;

    // The term's ancestors by the classification props (not TermTypes), sorted;
    // cached until an update changes the classification above the term.
    const QList<Id> &ancestors(Id term) const;
    // Memoises the ancestors of every term, after which ancestors() never
    // writes and the mirror may be read from several threads.
    void memoiseAncestors() const;
    // t fits T: t = T or T is an ancestor of t.
    bool fits(Id term, Id type) const;
    // A type-term has subclasses; the root Терм is the type of all, with or without.
    bool isTypeTerm(Id term) const { return !children.value(term).isEmpty() || term == rootTerm(); }
    // The terms below the given ones, and they themselves.
    QSet<Id> below(const QSet<Id> &terms) const;

    // Volume: the multiset of (predicate, slot pattern) the term takes part in.
    // The other live terms with exactly the same volume: the few with the lowest
    // IDs, and how many there are in all. Constant time, however many share it.
    QList<Id> sameVolume(Id term, qsizetype few, qsizetype *total) const;
    // The terms, live or not, whose volume hashes like the term's.
    QList<Id> volumeBucket(Id term) const
    {
        return m_termsByVolume.value(m_volume.value(term).key());
    }

private:
    struct Volume
    {
        quint64 sum = 0, sum2 = 0;
        qint64 size = 0;
        quint64 key() const;
        friend bool operator==(const Volume &, const Volume &) = default;
    };
    void addRow(const Columns &columns, const RowView &row, bool insert, Touched *touched);
    // Makes m_sameVolume again for these volume keys (all of them when null).
    void groupVolumes(const QSet<quint64> *keys);
    void index(Touched *touched, bool add);
    void indexProp(Id id, bool add, Touched *touched);
    void indexPropKey(Id id, bool add, Touched *touched);
    void indexPropTerms(Id id, bool add, Touched *touched);
    void indexPredicate(Id id, bool add, Touched *touched);
    void deriveRule(Id id);
    void addVolume(Id term, quint64 item, int delta, Touched *touched);
    void rebuildIndexes();
    // rebuildIndexes in four steps, so that read() can index the props on a
    // second thread while it reads the other tables.
    void clearIndexes();
    void indexAllProps(const std::function<void()> &viewsMade = {});
    void indexPropKeys();
    void indexTheRest();
    void makePropRecords(std::vector<std::pair<Id, PropRow>> &rows);

    bool m_bulk = false; // rebuilding: volumes are bucketed at the end
    QHash<Id, Volume> m_volume;
    // Per volume key shared by two or more live terms, those terms sorted: what
    // sameVolume reads, made once per change instead of once per term asked (a
    // thousand equal terms would otherwise cost a million steps).
    QHash<quint64, QList<Id>> m_sameVolume;
    QHash<quint64, QList<Id>> m_termsByVolume;
    // Node-based, so a reference to one entry survives the insertion of others.
    mutable std::unordered_map<Id, QList<Id>> m_ancestors;
    mutable QSet<Id> m_collecting;
};

} // namespace check
} // namespace sema
