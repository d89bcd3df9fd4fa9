#pragma once

#include "model/types.h"
#include "notation/ast.h"
#include "reason/facts.h"
#include "reason/planner.h"
#include "util/result.h"

#include <QString>

#include <vector>

namespace sema::reason {

class World;
struct Grounding;

struct ListedFact
{
    FactId fact = NoFact;
    notation::Pos pos;
    bool control = false; // '*': also watched during the next step
};

// One step of a plan with its sub-plans expanded: the rule, its terms, and
// the facts listed after it. A sub-plan's precondition is a step with no rule.
struct FlatStep
{
    Id rule = 0; // 0: only the facts are checked
    int no = 0;  // the plan's own step number
    QList<Id> terms;
    notation::Pos pos;
    QString label; // "step 3", or "step 3 (plan X, step 1)"
    std::vector<ListedFact> facts;
};

struct FlatPlan
{
    std::vector<ListedFact> precondition;
    std::vector<FlatStep> steps;
};

// A plan written in the paper's format (a parsed `План:`), its sub-plans
// named by the model's Scripts; errors name the file, line and column.
Result<FlatPlan> flatten(World &world, const notation::ScriptAst &plan, const QString &fileName);
// One of the model's Scripts.
Result<FlatPlan> flatten(World &world, Id script);

// What is wrong with a plan, placed at the step (0: the precondition list)
// and at the line and column of the plan's text it concerns.
struct PlanProblem
{
    int step = 0;
    int line = 0, column = 0;
    QString message;
};

struct PlanValidation
{
    bool valid = false;
    Plan plan; // the steps up to the first failing one, sub-plans expanded
    QList<PlanProblem> problems;
    Validities finalState; // after the last step, when valid
};

// Runs a flat plan from the grounding's initial state as the robot would:
// each step's action must be an Action rule applied to terms that fit its
// parameters, every precondition must hold with at least the rule's
// threshold, and every listed fact must hold where it is listed. Stops at
// the first failing step and says why.
PlanValidation checkPlan(World &world, const Grounding &g, const FlatPlan &plan);

} // namespace sema::reason
