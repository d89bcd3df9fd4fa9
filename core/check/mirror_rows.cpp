// The mirror's rows: reading the tables, and applying an edit's journal.
#include "mirror.h"
#include "mirrorutil.h"
#include "store/changeset.h"
#include "store/database.h"
#include "store/schema.h"

#include <QElapsedTimer>
#include <QScopeGuard>

#include <algorithm>
#include <future>
#include <thread>

namespace sema::check {

using detail::removeOne;

// The tables the mirror reads, and where their columns are in the layout of
// schema::Table::columns: looked up once, not per row.
enum class Tab {
    Terms,
    TermTypes,
    PredicateTypes,
    Predicates,
    PredicateTerms,
    Props,
    Groups,
    PropGroups,
    RuleTypes,
    Rules,
    RuleVariables,
    RuleStatements,
    Scripts,
    ScriptActions,
    ScriptActionTerms,
    ScriptConditions,
    Tasks,
    TaskGroups,
    TaskGoals,
    Other
};

struct Columns
{
    Tab tab = Tab::Other;
    QString table;
    int deleted, name, desc, typeId, termCount, termNo, termId, predicateId, propId, validity,
        paramCount, threshold, probability, varNo, varTermId, varName, predicateNo, varOrTerm,
        stepCount, stepNo, ruleOrScript, ruleOrScriptId, factId, contr, factNo, pos, groupId,
        goalNo;
};

const Columns &columnsOf(const QString &table)
{
    static const QHash<QString, Columns> all = [] {
        const char *names[] = {"Terms",
                               "TermTypes",
                               "PredicateTypes",
                               "Predicates",
                               "PredicateTerms",
                               "Props",
                               "Groups",
                               "PropGroups",
                               "RuleTypes",
                               "Rules",
                               "RuleVariables",
                               "RuleStatements",
                               "Scripts",
                               "ScriptActions",
                               "ScriptActionTerms",
                               "ScriptConditions",
                               "Tasks",
                               "TaskGroups",
                               "TaskGoals"};
        QHash<QString, Columns> h;
        for (const schema::Table &t : schema::tables()) {
            auto at = [&](const char *c) {
                return int(t.columns.indexOf(QLatin1String(c)));
            };
            Columns c{Tab::Other,         t.name,
                      at("Deleted"),      at("Name"),
                      at("Desc"),         at("TypeID"),
                      at("TermCount"),    at("TermNo"),
                      at("TermID"),       at("PredicateID"),
                      at("PropID"),       at("PropValidity"),
                      at("ParamCount"),   at("Threshold"),
                      at("Probability"),  at("VarNo"),
                      at("VarTermID"),    at("VarName"),
                      at("PredicateNo"),  at("VarOrTerm"),
                      at("StepCount"),    at("StepNo"),
                      at("RuleOrScript"), at("RuleOrScriptID"),
                      at("FactID"),       at("Contr"),
                      at("FactNo"),       at("Pos"),
                      at("GroupID"),      at("GoalNo")};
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

std::optional<qint64> optionalInt(const RowView &row, int column)
{
    if (row.isNull(column))
        return std::nullopt;
    return row.integer(column);
}

} // namespace

// Props come right after the predicates (whose types say which props are
// classification edges); the props are then made records and indexed on a
// second thread while this one reads the other tables.
Result<Mirror> Mirror::read(const Database &db, const std::function<bool(int)> &progress)
{
    bool cancelled = false;
    qint64 rowsRead = 0;
    Mirror m;
    std::vector<std::pair<Id, Id>> termTypeRows; // (TermID, TermTypeID)
    std::vector<std::pair<Id, PropRow>> propRows;
    QList<const schema::Table *> order;
    for (const schema::Table &t : schema::tables())
        if (t.name != QLatin1String("Props"))
            order << &t;
    order.insert(order.indexOf(&schema::table(QStringLiteral("PredicateTerms"))) + 1,
                 &schema::table(QStringLiteral("Props")));
    std::promise<void> viewsMade;
    std::thread propThread;
    auto joinProps = qScopeGuard([&] {
        if (propThread.joinable())
            propThread.join();
    });
    for (const schema::Table *table : order) {
        const schema::Table &t = *table;
        const int percent = int(100 * order.indexOf(table) / order.size());
        if (progress && !progress(percent))
            return Error{QString()};
        const Columns &c = columnsOf(t.name);
        // A file without the schema's keys may repeat one; the element tables
        // report it themselves (numbering checks), these only here.
        const bool keyless =
            db.flavour() == Database::Flavour::Paper &&
            (c.tab == Tab::TermTypes || c.tab == Tab::ScriptActionTerms ||
             c.tab == Tab::ScriptConditions || c.tab == Tab::TaskGroups || c.tab == Tab::TaskGoals);
        QSet<QString> keys;
        QElapsedTimer tableTimer;
        tableTimer.start();
        Status s = db.scanTable(
            t.name,
            [&](const RowView &row) {
                // A large table asks now and then too, so that a cancel is heard soon.
                if (progress && ++rowsRead % 65536 == 0 && !cancelled && !progress(percent))
                    cancelled = true;
                if (cancelled)
                    return;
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
                    propRows.push_back(
                        {row.integer(0), PropRow{row.integer(c.termNo), row.integer(c.predicateId),
                                                 row.integer(c.termId), !isDeleted(row, c)}});
                } else {
                    m.addRow(c, row, true, nullptr);
                }
            },
            {QStringLiteral("RecDate"), QStringLiteral("RecUser")}); // never checked: not read
        if (!s)
            return Error{s.error()};
        if (cancelled)
            return Error{QString()};
        if (qEnvironmentVariableIsSet("SEMA_PROFILE") && tableTimer.elapsed() > 20)
            qInfo("check: read %s %lld ms", qPrintable(t.name), tableTimer.elapsed());
        if (c.tab == Tab::Props) {
            m.clearIndexes();
            propThread = std::thread([&m, &propRows, &viewsMade] {
                m.makePropRecords(propRows);
                m.indexAllProps([&] { viewsMade.set_value(); });
            });
        }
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
    // A paper file has no Groups table: every group it names exists and is live.
    if (!db.hasTable(QStringLiteral("Groups")))
        for (GroupRec &g : m.groups)
            g.present = g.live = true;
    // This thread, done reading, builds propsByKey while the other finishes.
    viewsMade.get_future().wait();
    m.indexPropKeys();
    propThread.join();
    m.indexTheRest();
    if (qEnvironmentVariableIsSet("SEMA_PROFILE"))
        qInfo("check: records and indexes %lld ms after the last table", timer.elapsed());
    return m;
}

void Mirror::makePropRecords(std::vector<std::pair<Id, PropRow>> &rows)
{
    // A Sema file yields Props in key order; a paper file in any.
    auto byId = [](const auto &a, const auto &b) {
        return a.first < b.first;
    };
    if (!std::is_sorted(rows.begin(), rows.end(), byId))
        std::stable_sort(rows.begin(), rows.end(), byId);
    props.reserve(qsizetype(rows.size() / 2 + 1));
    for (size_t i = 0, j = 0; i < rows.size(); i = j) {
        while (j < rows.size() && rows[j].first == rows[i].first)
            ++j;
        PropRows &list = props[rows[i].first].rows;
        for (size_t k = i; k < j; ++k)
            list << rows[k].second;
    }
}

void Mirror::addRow(const Columns &c, const RowView &row, bool insert, Touched *touched)
{
    const Id id = row.integer(0);
    const bool live = !isDeleted(row, c);
    auto header = [&](auto &hash, QSet<Id> *touchedSet) -> auto *
    {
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
    case Tab::RuleTypes: {
        QSet<qint64> &types = c.tab == Tab::PredicateTypes ? predicateTypes : ruleTypes;
        if (insert)
            types.insert(id);
        else
            types.remove(id);
        if (touched) // every predicate or rule may now name an unknown type
            touched->everything = true;
        return;
    }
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
        insertOrRemove(
            props[id].rows,
            PropRow{row.integer(c.termNo), row.integer(c.predicateId), row.integer(c.termId), live},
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
        insertOrRemove(
            rules[id].vars,
            VarRow{row.integer(c.varNo), row.integer(c.varTermId), row.text(c.varName), live},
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
        insertOrRemove(tasks[id].groups,
                       TaskGroupRow{row.integer(c.pos), row.integer(c.groupId), live}, insert);
        return;
    case Tab::TaskGoals:
        mark(&Touched::tasks);
        insertOrRemove(tasks[id].goals,
                       TaskGoalRow{row.integer(c.goalNo), row.integer(c.factId), live}, insert);
        return;
    }
}

Touched Mirror::apply(const ChangeSet &changes, bool forward)
{
    stateFacts.clear();
    Touched t;
    // First the keys: which elements the journal touches (read off the rows by
    // adding them to a scratch mirror).
    {
        Mirror probe;
        Touched scratch;
        for (const RowChange &rc : changes.rows)
            for (const QVariantList *row : {&rc.before, &rc.after})
                if (!row->isEmpty())
                    probe.addRow(columnsOf(rc.table->name), VariantRow(*row), true, &scratch);
        t.terms = scratch.terms;
        t.termTypes = scratch.termTypes;
        t.predicates = scratch.predicates;
        t.props = scratch.props;
        t.groups = scratch.groups;
        t.rules = scratch.rules;
        t.scripts = scratch.scripts;
        t.tasks = scratch.tasks;
        t.everything = scratch.everything;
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
    // Undone, the journal is replayed last row first, as Writer::revert does: a
    // row changed twice must come back to its first state.
    for (qsizetype k = 0; k < changes.rows.size(); ++k) {
        const RowChange &rc = changes.rows[forward ? k : changes.rows.size() - 1 - k];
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
    if (classificationChanged || t.everything) {
        rebuildIndexes();
        t.everything = true;
        return t;
    }
    index(&t, true);
    for (auto it = wasLive.cbegin(); it != wasLive.cend(); ++it)
        if (it.value() != isLiveTerm(it.key()))
            t.termLiveness.insert(it.key());
    // A group left by a term is the group of the peers it leaves behind.
    QSet<quint64> volumeKeys;
    for (const QSet<Id> *ids : {&t.terms, &t.volumeChanged, &t.volumePeers})
        for (Id id : *ids)
            volumeKeys.insert(m_volume.value(id).key());
    groupVolumes(&volumeKeys);
    t.below = below(t.below) + below0;
    for (Id id : t.below)
        m_ancestors.erase(id);
    return t;
}

} // namespace sema::check
