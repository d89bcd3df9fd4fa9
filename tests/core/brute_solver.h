#pragma once

// An independent brute-force planner for tst_planner_brute (issue 5, item 9).
//
// The solver reads the model only through the Model API (no World, no
// grounding, no GraphPlan): it grounds every rule by the cross product of its
// parameters' types, then searches breadth-first over whole states (fact ->
// validity), one parallel step at a time, for the fewest steps and, among
// plans of that length, the highest validity.

#include "model/model.h"
#include "reason/planner.h"
#include "reason/world.h"

#include <QList>
#include <QString>

#include <map>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace sema::brute {

// What one parallel step means. All three share: every action of the step
// applies in the state before it (each precondition present with validity >=
// the rule's threshold); no action deletes a precondition or an Effect+ of
// another (a fact an action both deletes and adds is no delete: all Effect-
// are applied, then all Effect+); a fact two actions of the step add gets the
// lower of their validities; the plan's validity is the minimum over every
// step's preconditions and the goals at the end.
enum class Semantics {
    // Nothing more: each action's validity is that of its preconditions in
    // the state before the step. This is the semantics of the issue as
    // written; a step can then depend on the order its actions are done in
    // (an action that adds a fact at a lower validity than it had can make
    // another action of the step fall below its threshold).
    Brief,
    // And every order of the step must be valid (GraphPlan's independence,
    // extended to validities): an action's validity is lowered to that of
    // any action of the step that adds one of its preconditions
    // (transitively), and must still reach its threshold.
    Independent,
    // And actions of a step that add the same fact share the lowest of their
    // validities for all their effects. This is what an encoding of "fact
    // holds with validity >= level" as STRIPS facts can express: two actions
    // adding the same fact at different levels delete each other's adds.
    Leveled,
};

const char *semanticsName(Semantics s);

constexpr int GoalThreshold = 50; // DESIGN §3: goals must hold with validity >= 50

using Key = std::vector<Id>; // a ground fact: the predicate, then its terms

struct Action
{
    Id rule = 0;
    QList<Id> binding;
    std::vector<int> pre, add, del; // fact indices, distinct
    int threshold = DefaultThreshold;
};

// A planning problem: a model's rules, bound, and a context's facts and goals.
struct Problem
{
    std::map<Key, int> index;
    std::vector<Key> keys;
    std::vector<int> initial; // per fact, 0 = false
    std::vector<Action> actions;
    std::map<std::pair<Id, Key>, int> actionOf; // (rule, binding) -> action
    std::vector<int> goals;
    QString error; // what the solver cannot read (then the case is not compared)

    int fact(const Key &k)
    {
        const auto [it, added] = index.emplace(k, static_cast<int>(keys.size()));
        if (added)
            keys.push_back(k);
        return it->second;
    }
    std::string initialState() const
    {
        std::string s(keys.size(), '\0');
        for (std::size_t f = 0; f < initial.size(); ++f)
            s[f] = static_cast<char>(initial[f]);
        return s;
    }
};

int validityIn(const std::string &s, int f);

// Reads the model's typing, rules and the context's facts; the goals are
// given (a task's, or facts chosen by the random test).
Problem readProblem(const Model &m, const QList<Id> &context, const std::vector<Key> &goals);

struct Answer
{
    bool found = false;
    int levels = 0;
    int validity = 0;
    bool gaveUp = false; // the instance was too big for the budget
};

class Solver
{
public:
    static constexpr int MaxApplicable = 10;

    Solver(const Problem &p, Semantics sem);

    bool applicable(const std::string &s, int a) const;
    bool interfere(int a, int b) const
    {
        return m_interferes[static_cast<std::size_t>(a) * m_n + static_cast<std::size_t>(b)];
    }

    // Applies a set of pairwise non-interfering actions, all applicable in s.
    // False when the set is no step under the semantics; else out is the next
    // state and least the lowest validity of the step's actions.
    bool
    step(const std::string &s, const std::vector<int> &set, std::string &out, int &least) const;

    // The goals' lowest validity in s, or -1 when one is below the goal threshold.
    int goalValidity(const std::string &s) const;

    // Breadth-first over states, one parallel step per level. A state is only
    // expanded at the first level it is reached at (a shortest plan never
    // passes a state later than that), keeping the best validity so far.
    Answer solve(qint64 budget) const;

private:
    struct Search
    {
        std::unordered_set<std::string> seen;      // states of earlier levels
        std::unordered_map<std::string, int> next; // the next level, best validity so far
        std::vector<int> app, chosen;
        std::string out;
        int least = 100;
        qint64 work = 0, budget = 0;
    };

    // Every non-empty set of pairwise non-interfering applicable actions that
    // extends search.chosen with actions from app[from...]; false over budget.
    bool extend(Search &search, const std::string &s, std::size_t from) const;

private:
    const Problem &m_p;
    Semantics m_sem;
    std::size_t m_n;
    std::vector<char> m_interferes, m_addsPre, m_coAdd; // [a * n + b]
    mutable std::vector<int> m_val, m_mark;             // scratch of step()
    mutable int m_stamp = 0;
};

QString keyText(const Model &m, const Key &k);
QString actionText(const Model &m, const Action &a);

// Replays the planner's plan in the solver's semantics: the empty string when
// it is a plan whose validity is plan.validity, else what is wrong. Counts the
// steps whose validity is not the one their preconditions had before the
// parallel step (the planner annotates its steps one after another).
QString replay(const Model &m,
               const reason::World &world,
               const Problem &p,
               Semantics sem,
               const reason::Plan &plan,
               int *stepValidityDiffs = nullptr);

QString planText(const Model &m, const reason::Plan &plan);

} // namespace sema::brute
