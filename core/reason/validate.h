#pragma once

#include "reason/flatten.h"
#include "util/result.h"

#include <QList>
#include <QString>

namespace sema::reason {

class World;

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
