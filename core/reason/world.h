#pragma once

#include "model/types.h"
#include "reason/facts.h"
#include "util/result.h"

#include <QHash>
#include <QList>
#include <QSet>

#include <optional>
#include <unordered_map>
#include <vector>

namespace sema {
class Model;
}

namespace sema::reason {

// What the reasoner needs of a model, read once: the classification (for
// typing), the props as facts, the groups' validities and the rules. The
// planner, the validator and the simulator work on this snapshot, never on
// the database, so a plan is a pure function of it.
class World final
{
public:
    explicit World(const Model &model);

    const Model &model() const { return *m_model; }
    FactTable &facts() { return m_facts; }
    const FactTable &facts() const { return m_facts; }
    const QList<Rule> &rules() const { return m_rules; }
    const Rule *rule(Id id) const;

    // The terms strictly below type in the classification DAG, sorted: what a
    // parameter of that type binds to (the paper: "дочерние Термы или Термы-
    // Константы, относящиеся к данному типу"). Read from the live
    // classification props, as the export writes TermTypes for the robot.
    const std::vector<Id> &below(Id type) const;
    bool isBelow(Id term, Id type) const;
    bool isClassification(Id predicate) const { return m_classification.contains(predicate); }
    int arity(Id predicate) const { return m_arity.value(predicate, -1); }

    // The validity of each fact in a context: groups in order, a later group
    // overriding an earlier one; a fact no group holds, or holds at 0, is false.
    Validities context(const QList<Id> &groups) const;
    // The group of the context whose validity the fact has there: the last
    // one holding it (later groups override earlier ones); none when no group
    // does (a fact derived by a Logic rule) or the last says 0.
    std::optional<Id> supplier(const QList<Id> &groups, FactId f) const;
    // The fact a live prop states.
    FactId propFact(Id propId) const { return m_propFact.value(propId, NoFact); }
    // A prop stating the fact, if the model has one.
    std::optional<Id> factProp(FactId f) const;
    // A saved task's goal facts; an error naming the prop when one is gone.
    Result<std::vector<FactId>> taskGoals(const Task &task) const;

private:
    const Model *m_model;
    FactTable m_facts;
    QList<Rule> m_rules;
    QHash<Id, int> m_ruleIndex;
    QHash<Id, QList<Id>> m_children;
    QSet<Id> m_classification;
    QHash<Id, int> m_arity;
    QHash<Id, FactId> m_propFact;
    std::unordered_map<FactId, Id> m_factProp;
    QHash<Id, QList<std::pair<FactId, int>>> m_members; // group -> (fact, validity)
    mutable std::unordered_map<Id, std::vector<Id>> m_below;
};

} // namespace sema::reason
