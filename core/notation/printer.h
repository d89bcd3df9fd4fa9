#pragma once

#include "model/types.h"
#include "notation/keywords.h"

#include <QHash>
#include <QSet>
#include <QString>
#include <QStringList>

#include <functional>
#include <optional>
#include <unordered_map>

namespace sema {
class Model;
}

namespace sema::notation {

// Names of everything a printed element refers to. Each name (and prop) is
// read on demand through the model's per-ID reads and cached; preload() reads
// them all at once instead, for printing the whole model. Only live elements
// have names: a dead ID prints as its number.
class NameTable final
{
public:
    explicit NameTable(const Model &model, bool preload = false);

    // Reads every name and every live prop at once (a whole dump).
    void preload() const;

    QString term(Id id) const;
    QString predicate(Id id) const;
    QString rule(Id id) const;
    QString script(Id id) const;
    QString group(Id id) const;
    QString predicateType(int typeId) const;
    QString fact(Id propId) const;
    QString fact(Id predicateId, const QList<Id> &terms) const;
    // A live prop; the pointer stays valid as long as the table.
    const Prop *prop(Id id) const;
    // Every live prop (read all at once on first use).
    const QHash<Id, Prop> &props() const;
    Id defaultClassification() const;

private:
    QString cached(QHash<Id, QString> &cache, Id id, const std::function<QString(Id)> &read) const;

    const Model *m_model;
    mutable bool m_all = false;      // every name read: a miss is a dead ID
    mutable bool m_allProps = false; // m_props holds every live prop
    mutable QHash<Id, QString> m_terms, m_predicates, m_rules, m_scripts, m_groups;
    mutable std::optional<QHash<int, QString>> m_types;
    mutable QHash<Id, Prop> m_props;
    mutable std::unordered_map<Id, std::optional<Prop>> m_propCache; // node-stable
    mutable std::optional<Id> m_classification;
};

// One step of a plan as printed: its action, and the facts checked after it
// (each already printed, with its '*' when it is a control fact).
struct PlanTextStep
{
    QString action;
    QStringList facts;
};

// A plan in the paper's format (§6), as a Script prints: what the planner
// prints too, so that its plans load back as Scripts.
QString planText(Language lang,
                 const QString &name,
                 const QString &desc,
                 const QStringList &precondition,
                 const QList<PlanTextStep> &steps);

class Printer final
{
public:
    Printer(const Model &model, Language lang = Language::Russian);

    // The whole model, in the order of docs/notation.md; dump → load → dump is identical.
    QString model() const;
    // One element's definition as model() prints it, with its section heading
    // ("Термы:\n  Шкаф это Мебель\n"; a group with all its facts). A term lists
    // only the superclasses no group holds: the others are printed by their
    // groups. Empty for an ID that names no live element.
    QString term(Id id) const;
    QString predicate(Id id) const;
    QString group(Id id) const;
    QString rule(const Rule &r) const;
    QString script(const Script &s) const;
    QString task(const Task &t) const;

private:
    // Where model() puts each prop: built once, on first use, from the model
    // as it was then (like the names).
    struct Layout
    {
        QHash<Id, QList<Membership>> byGroup; // live groups and props, in print order
        QHash<Id, QList<Id>> parents;         // classification edges in no group, per child
        QList<Id> ungrouped;                  // props in no group, edges excepted
    };
    const Layout &layout() const;
    // One term's parents and one group's members as layout() has them, read
    // for that element only while there is no layout.
    QList<Id> parents(Id termId) const;
    QList<Membership> members(Id groupId) const;
    bool inLiveGroup(Id propId) const;
    bool isEdge(const Prop &p) const;
    QString factText(Id propId) const; // an edge is written "A это B"
    QString termEntry(const Term &t, const QList<Id> *parents) const;
    QString predicateEntry(const Predicate &p) const;
    QString groupText(const Group &g, const QList<Membership> &members) const;
    QString kw(Keyword k) const { return spelling(k, m_lang); }
    QString name(const QString &n) const;
    QString statement(const Statement &st) const;
    QString section(Keyword k, const QStringList &items) const;
    QStringList facts(const QList<ScriptFact> &facts) const;

    const Model &m_model;
    Language m_lang;
    NameTable m_names;
    mutable std::optional<Layout> m_layout;
    mutable std::optional<QSet<Id>> m_liveGroups;
};

} // namespace sema::notation
