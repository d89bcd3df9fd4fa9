// The catalog of checks: ids, severities and texts, in the order of docs/checks.md.
#include "diagnostic.h"

#include <QCoreApplication>
#include <QHash>

namespace sema::check {

namespace {

#define T(text) QT_TRANSLATE_NOOP("Checks", text)
constexpr Severity E = Severity::Error;
constexpr Severity W = Severity::Warning;
using C = CheckId;

const CheckInfo catalog[] = {
    {C::TermEmptyName, "term.empty-name", E, T("The term has an empty name."), T("Give it a name.")},
    {C::TermDuplicateName, "term.duplicate-name", E,
     T("Another live term has the same name «%1» (ID %2)."), T("Rename one of them.")},
    {C::TermNaming, "term.naming", W,
     T("The name has white space; names are words joined by hyphens."), T("Rename it «%1».")},
    {C::TermDescTooLong, "term.desc-too-long", E,
     T("The description has %1 characters; the robot's database allows 255."),
     T("Shorten it to 255 characters.")},
    {C::TermCycle, "term.cycle", E, T("The term is on a classification cycle: %1."),
     T("Remove one of the ЭТО props on the cycle.")},
    {C::TermStaleClosure, "term.stale-closure", E,
     T("TermTypes disagree with the classification props: ancestors missing: %1; extra: %2."),
     T("Edit the term's superclasses in Sema, or export: export --robot recomputes TermTypes."),
     true},
    {C::TermOutsideHierarchy, "term.outside-hierarchy", W,
     T("No chain of classification props leads from the term to %1, so no slot or parameter "
       "accepts it."),
     T("Add a superclass.")},
    {C::TermSameVolume, "term.same-volume", W,
     T("The term has the same volume as %1: it takes part in the same predicates and props in "
       "the same places, so the robot cannot tell them apart."),
     T("Add a prop that tells them apart, or merge them.")},

    {C::PredicateEmptyName, "predicate.empty-name", E, T("The predicate has an empty name."),
     T("Give it a name.")},
    {C::PredicateDuplicateName, "predicate.duplicate-name", E,
     T("Another live predicate has the same name «%1» (ID %2)."), T("Rename one of them.")},
    {C::PredicateNameCase, "predicate.name-case", W, T("The name is not in upper case."),
     T("Rename it «%1».")},
    {C::PredicateDescTooLong, "predicate.desc-too-long", E,
     T("The description has %1 characters; the robot's database allows 255."),
     T("Shorten it to 255 characters.")},
    {C::PredicateTermCount, "predicate.term-count", E,
     T("TermCount is %1, but the template has %2 slots."),
     T("Make TermCount the number of slots.")},
    {C::PredicateSlotNumbering, "predicate.slot-numbering", E,
     T("The slots are numbered %1; expected 1 to %2."), T("Renumber the slots.")},
    {C::PredicateMissingTerm, "predicate.missing-term", E,
     T("Slot %1 names %2, which is not a live term."), T("Choose a live type-term.")},
    {C::PredicateConstantSlot, "predicate.constant-slot", E,
     T("Slot %1 holds %2, a constant term (it has no subclasses); predicates relate "
       "type-terms."),
     T("Use the constant's type, or add subclasses to %2.")},
    {C::PredicateUnknownType, "predicate.unknown-type", E,
     T("TypeID %1 is not a predicate type."),
     T("Choose Свойство, Классификация, Состояние, Позиция or Принадлежность.")},
    {C::PredicateClassificationArity, "predicate.classification-arity", E,
     T("The classification predicate has %1 slots; classification relates two terms."),
     T("Give it two slots: the subclass and the class.")},

    {C::PropMissingPredicate, "prop.missing-predicate", E,
     T("The prop's predicate %1 is not a live predicate."),
     T("Delete the prop, or restore the predicate.")},
    {C::PropMixedPredicates, "prop.mixed-predicates", E,
     T("The prop's rows name different predicates: %1."),
     T("Make every row of the prop name one predicate.")},
    {C::PropArity, "prop.arity", E, T("The prop has %1 terms, but %2 has %3 slots."),
     T("Add or remove terms.")},
    {C::PropSlotNumbering, "prop.slot-numbering", E,
     T("The prop's rows are numbered %1; expected 1 to %2."), T("Renumber the rows.")},
    {C::PropMissingTerm, "prop.missing-term", E, T("Slot %1 names %2, which is not a live term."),
     T("Choose a live term.")},
    {C::PropSlotType, "prop.slot-type", E, T("Slot %1 holds %2, which is not a %3."),
     T("Choose a term of type %3, or classify %2 under %3.")},
    {C::PropDuplicate, "prop.duplicate", W,
     T("The same predicate with the same terms is also stored as prop %1."),
     T("Keep one of them and move its group validities to it.")},
    {C::PropNoGroup, "prop.no-group", W,
     T("The prop is in no group, so it is false in every context."),
     T("Add it to a group with a validity, or delete it.")},

    {C::GroupValidityRange, "group.validity-range", E,
     T("%1 has validity %2; a validity is 0 to 100."), T("Set a validity from 0 to 100.")},
    {C::GroupDuplicateMember, "group.duplicate-member", E, T("%1 is in the group %2 times."),
     T("Keep one of its rows.")},
    {C::GroupMissingProp, "group.missing-prop", E,
     T("A membership names prop %1, which does not exist."), T("Remove the membership.")},
    {C::GroupConflictingStates, "group.conflicting-states", W,
     T("%1 and %2 are both facts here: two different states of %3."),
     T("Lower the validity of one of them, or move it to another group.")},

    {C::RuleEmptyName, "rule.empty-name", E, T("The rule has an empty name."), T("Give it a name.")},
    {C::RuleDuplicateName, "rule.duplicate-name", E,
     T("Another live rule has the same name «%1» (ID %2)."), T("Rename one of them.")},
    {C::RuleDescTooLong, "rule.desc-too-long", E,
     T("The description has %1 characters; the robot's database allows 255."),
     T("Shorten it to 255 characters.")},
    {C::RuleUnknownType, "rule.unknown-type", E, T("TypeID %1 is not a rule type."),
     T("Choose Логика, Действие or Событие.")},
    {C::RuleParamCount, "rule.param-count", E, T("ParamCount is %1, but the rule has %2 parameters."),
     T("Make ParamCount the number of parameters.")},
    {C::RuleParamNumbering, "rule.param-numbering", E,
     T("The parameters are numbered %1; expected 1 to %2."),
     T("Renumber the parameters.")},
    {C::RuleVarName, "rule.var-name", E,
     T("Parameter %1 is named «%2»; a variable's name starts with ?."), T("Rename it «?%2».")},
    {C::RuleDuplicateVar, "rule.duplicate-var", E, T("Parameters %2 are all named %1."),
     T("Rename all but one of them.")},
    {C::RuleMissingTerm, "rule.missing-term", E, T("The rule names %1, which is not a live term."),
     T("Choose a live term.")},
    {C::RuleMissingPredicate, "rule.missing-predicate", E,
     T("The statement's predicate %1 is not a live predicate."), T("Choose a live predicate.")},
    {C::RuleStatementArity, "rule.statement-arity", E,
     T("The statement gives %1 %2 terms in slots %3; the predicate has %4 slots."),
     T("Give one term per slot.")},
    {C::RuleUndeclaredVar, "rule.undeclared-var", E,
     T("The precondition uses %1, which is not a parameter."), T("Declare %1 in the parameters.")},
    {C::RuleEffectVarNotParam, "rule.effect-var-not-param", E,
     T("The effect uses %1, which is not a parameter, so the effect cannot be grounded."),
     T("Declare %1 in the parameters, or use a constant.")},
    {C::RuleVarTypeMismatch, "rule.var-type-mismatch", E,
     T("The statement types %1 as %2, but the parameter is a %3."),
     T("Make the statement use the parameter's type %3.")},
    {C::RuleConstantSlotType, "rule.constant-slot-type", E,
     T("The constant %1 in slot %2 of %3 is not a %4."), T("Choose a term of type %4.")},
    {C::RuleVarSlotType, "rule.var-slot-type", E,
     T("%1 is a %2, but slot %3 of %4 takes a %5, and the two types have no term in common: no "
       "binding can fit."),
     T("Change the type of %1, or the statement.")},
    {C::RuleVarSlotPartial, "rule.var-slot-partial", W,
     T("%1 is a %2, but slot %3 of %4 takes a %5: only some bindings of %1 fit."),
     T("Narrow the type of %1 to %5.")},
    {C::RuleUnusedParam, "rule.unused-param", W, T("Parameter %1 is used in no statement."),
     T("Use it, or remove it.")},
    {C::RuleThresholdRange, "rule.threshold-range", E,
     T("The threshold is %1; a threshold is 0 to 100."), T("Set it from 0 to 100.")},
    {C::RuleProbabilityRange, "rule.probability-range", E,
     T("The probability is %1; a probability is 0 to 100."), T("Set it from 0 to 100.")},
    {C::RuleEventWithoutProbability, "rule.event-without-probability", W,
     T("The event has no probability, so the simulator never fires it."),
     T("Give it a probability.")},
    {C::RuleProbabilityNotEvent, "rule.probability-not-event", W,
     T("The rule has probability %1, but only events use one."),
     T("Remove the probability, or make the rule an event.")},
    {C::RuleNeverApplicable, "rule.never-applicable", W,
     T("Precondition %1 (%2) can never hold: no group has a fitting prop with validity %3 or "
       "more, and no rule's Effect+ makes one."),
     T("Add the missing facts to a group, or fix the precondition.")},

    {C::ScriptEmptyName, "script.empty-name", E, T("The script has an empty name."),
     T("Give it a name.")},
    {C::ScriptDuplicateName, "script.duplicate-name", E,
     T("Another live script has the same name «%1» (ID %2)."), T("Rename one of them.")},
    {C::ScriptDescTooLong, "script.desc-too-long", E,
     T("The description has %1 characters; the robot's database allows 255."),
     T("Shorten it to 255 characters.")},
    {C::ScriptStepCount, "script.step-count", E, T("StepCount is %1, but the script has %2 steps."),
     T("Make StepCount the number of steps.")},
    {C::ScriptStepNumbering, "script.step-numbering", E,
     T("The step numbers %1 do not fit the steps 1 to %2."), T("Renumber the steps.")},
    {C::ScriptStepMissing, "script.step-missing", E,
     T("Step %1 names %2, which is not a live rule or script."),
     T("Choose a live Action rule or script.")},
    {C::ScriptStepNotAction, "script.step-not-action", E,
     T("Step %1 names %2, which is not an Action rule; only actions are plan steps."),
     T("Choose an Action rule.")},
    {C::ScriptStepTermCount, "script.step-term-count", E,
     T("Step %1 gives %2 %3 terms, but it has %4 parameters."), T("Give one term per parameter.")},
    {C::ScriptStepTermType, "script.step-term-type", E,
     T("Step %1 binds parameter %2 to %3, which does not fit %4."),
     T("Choose a term of type %4 (for a fixed parameter, %4 itself).")},
    {C::ScriptMissingTerm, "script.missing-term", E,
     T("Step %1 names %2, which is not a live term."), T("Choose a live term.")},
    {C::ScriptSubscriptCycle, "script.subscript-cycle", E,
     T("The script calls itself through sub-scripts: %1."),
     T("Remove one of the sub-script steps on the cycle.")},
    {C::ScriptConditionMissingProp, "script.condition-missing-prop", E,
     T("The facts of step %1 name prop %2, which is not a live prop."),
     T("Remove the fact, or restore the prop.")},
    {C::ScriptControlInEmpty, "script.control-in-empty", E,
     T("The script has no steps, but its precondition marks %1 as a control fact."),
     T("Clear the control mark, or add steps.")},

    {C::TaskContextMissingGroup, "task.context-missing-group", E,
     T("The context names group %1, which is not a live group."),
     T("Remove it from the context.")},
    {C::TaskGoalMissing, "task.goal-missing", E, T("Goal %1 names prop %2, which is not a live prop."),
     T("Remove the goal.")},
    {C::TaskGoalMissingPredicate, "task.goal-missing-predicate", E,
     T("Goal %1 uses the predicate %2, which is not a live predicate."),
     T("Choose a live predicate.")},
    {C::TaskGoalMissingTerm, "task.goal-missing-term", E,
     T("Goal %1 names %2, which is not a live term."), T("Choose a live term.")},
    {C::TaskGoalArity, "task.goal-arity", E,
     T("Goal %1 (%2) has %3 terms, but its predicate has %4 slots."), T("Add or remove terms.")},

    {C::ModelNoRoot, "model.no-root", E,
     T("There is no live term Терм, the root of the classification."),
     T("Create the term Терм, or restore it.")},
    {C::ModelDuplicateKey, "model.duplicate-key", E,
     T("Table %1 has more than one row with the key %2; only the last one is checked."),
     T("Delete one of the rows.")},
};
#undef T

static_assert(std::size(catalog) == size_t(CheckId::Count_), "one catalog entry per check");

} // namespace

const CheckInfo &info(CheckId check)
{
    Q_ASSERT(catalog[int(check)].check == check);
    return catalog[int(check)];
}

const CheckInfo *findCheck(const QString &id)
{
    static const QHash<QString, const CheckInfo *> byId = [] {
        QHash<QString, const CheckInfo *> h;
        for (const CheckInfo &c : catalog)
            h.insert(QString::fromLatin1(c.id), &c);
        return h;
    }();
    return byId.value(id);
}

size_t qHash(const ElementRef &e, size_t seed)
{
    return qHashMulti(seed, int(e.kind), e.id, e.member);
}

} // namespace sema::check
