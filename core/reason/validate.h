#pragma once

#include "reason/planner.h"
#include "util/result.h"

#include <QList>
#include <QString>

namespace sema::reason {

class World;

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
};

// Checks a plan written in the paper's format (a Script's notation, by hand
// or by another planner) step by step in a context, as the robot would run
// it: each step's action must be an Action rule applied to terms that fit its
// parameters, every precondition must hold with at least the rule's
// threshold, and every fact the plan lists must hold where it is listed.
// Stops at the first failing step and says why: the fact is missing (and
// which step deleted it), or its validity is below the threshold (both
// numbers). Sub-plans (`План: Name`) are the model's Scripts. An error (not
// a problem) when the text is not one plan in the notation.
Result<PlanValidation> validatePlan(World &world,
                                    const QList<Id> &context,
                                    const QString &text,
                                    const QString &fileName = {});

} // namespace sema::reason
