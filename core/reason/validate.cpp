#include "reason/validate.h"

#include "notation/parser.h"
#include "reason/grounding.h"
#include "reason/world.h"

#include <QCoreApplication>

namespace sema::reason {

namespace {

class Tr
{
    Q_DECLARE_TR_FUNCTIONS(Validator)
};

} // namespace

Result<PlanValidation>
validatePlan(World &world, const QList<Id> &context, const QString &text, const QString &fileName)
{
    const Result<notation::Document> doc = notation::parse(text, fileName);
    if (!doc)
        return Error{doc.error()};
    const qsizetype others = doc->terms.size() + doc->predicates.size() + doc->groups.size() +
                             doc->ungroupedProps.size() + doc->rules.size() + doc->tasks.size();
    if (doc->scripts.size() != 1 || others != 0)
        return Error{Tr::tr("%1: expected exactly one plan (План: …), found %2 plan(s) and %3 "
                            "other element(s)")
                         .arg(fileName.isEmpty() ? Tr::tr("the text") : fileName)
                         .arg(doc->scripts.size())
                         .arg(others)};
    Result<FlatPlan> flat = flatten(world, doc->scripts.first(), fileName);
    if (!flat)
        return Error{flat.error()};
    const Grounding g = ground(world, world.context(context));
    if (g.overflowed) // a plan judged against part of the bindings could be wrongly refused
        return Error{g.warnings.last()};
    return checkPlan(world, g, *flat);
}

} // namespace sema::reason
