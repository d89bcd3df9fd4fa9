// The catalog of checks: ids, severities and texts, in the order of docs/checks.md.
#include "diagnostic.h"

#include <QCoreApplication>
#include <QHash>

namespace sema::check {

namespace {

constexpr Severity E = Severity::Error;
constexpr Severity W = Severity::Warning;
using C = CheckId;

const CheckInfo catalog[] = {
    {C::TermEmptyName, "term.empty-name", E, QT_TRANSLATE_NOOP("Checks", "The term has an empty name."), QT_TRANSLATE_NOOP("Checks", "Give it a name.")},
    {C::TermDuplicateName, "term.duplicate-name", E,
     QT_TRANSLATE_NOOP("Checks", "Another live term has the same name «%1» (ID %2)."), QT_TRANSLATE_NOOP("Checks", "Rename one of them.")},
    {C::TermNaming, "term.naming", W,
     QT_TRANSLATE_NOOP("Checks", "The name has white space; names are words joined by hyphens."), QT_TRANSLATE_NOOP("Checks", "Rename it «%1».")},
    {C::TermDescTooLong, "term.desc-too-long", E,
     QT_TRANSLATE_NOOP("Checks", "The description has %1 characters; the robot's database allows 255."),
     QT_TRANSLATE_NOOP("Checks", "Shorten it to 255 characters.")},
    {C::TermCycle, "term.cycle", E, QT_TRANSLATE_NOOP("Checks", "The term is on a classification cycle: %1."),
     QT_TRANSLATE_NOOP("Checks", "Remove one of the ЭТО props on the cycle.")},
    {C::TermStaleClosure, "term.stale-closure", E,
     QT_TRANSLATE_NOOP("Checks", "TermTypes disagree with the classification props: ancestors missing: %1; extra: %2."),
     QT_TRANSLATE_NOOP("Checks", "Edit the term's superclasses in Sema, or export: export --robot recomputes TermTypes."),
     true},
    {C::TermOutsideHierarchy, "term.outside-hierarchy", W,
     QT_TRANSLATE_NOOP("Checks", "The term has no superclass, so neither it nor the terms below it are under %1: no "
       "slot or parameter accepts them."),
     QT_TRANSLATE_NOOP("Checks", "Add a superclass: «%2» это %1, or это a type below %1.")},
    {C::TermSameVolume, "term.same-volume", W,
     QT_TRANSLATE_NOOP("Checks", "The term has the same volume as %1: it takes part in the same predicates and props in "
       "the same places, so the robot cannot tell them apart."),
     QT_TRANSLATE_NOOP("Checks", "Add a prop that tells them apart, or merge them.")},

    {C::PredicateEmptyName, "predicate.empty-name", E, QT_TRANSLATE_NOOP("Checks", "The predicate has an empty name."),
     QT_TRANSLATE_NOOP("Checks", "Give it a name.")},
    {C::PredicateDuplicateName, "predicate.duplicate-name", E,
     QT_TRANSLATE_NOOP("Checks", "Another live predicate has the same name «%1» (ID %2)."), QT_TRANSLATE_NOOP("Checks", "Rename one of them.")},
    {C::PredicateNameCase, "predicate.name-case", W, QT_TRANSLATE_NOOP("Checks", "The name is not in upper case."),
     QT_TRANSLATE_NOOP("Checks", "Rename it «%1».")},
    {C::PredicateDescTooLong, "predicate.desc-too-long", E,
     QT_TRANSLATE_NOOP("Checks", "The description has %1 characters; the robot's database allows 255."),
     QT_TRANSLATE_NOOP("Checks", "Shorten it to 255 characters.")},
    {C::PredicateTermCount, "predicate.term-count", E,
     QT_TRANSLATE_NOOP("Checks", "TermCount is %1, but the template has %2 slots."),
     QT_TRANSLATE_NOOP("Checks", "Make TermCount the number of slots.")},
    {C::PredicateSlotNumbering, "predicate.slot-numbering", E,
     QT_TRANSLATE_NOOP("Checks", "The slots are numbered %1; expected 1 to %2."), QT_TRANSLATE_NOOP("Checks", "Renumber the slots.")},
    {C::PredicateMissingTerm, "predicate.missing-term", E,
     QT_TRANSLATE_NOOP("Checks", "Slot %1 names %2, which is not a live term."), QT_TRANSLATE_NOOP("Checks", "Choose a live type-term.")},
    {C::PredicateConstantSlot, "predicate.constant-slot", E,
     QT_TRANSLATE_NOOP("Checks", "Slot %1 holds %2, a constant term (it has no subclasses); predicates relate "
       "type-terms."),
     QT_TRANSLATE_NOOP("Checks", "Use the constant's type, or add subclasses to %2.")},
    {C::PredicateUnknownType, "predicate.unknown-type", E,
     QT_TRANSLATE_NOOP("Checks", "TypeID %1 is not a predicate type."),
     QT_TRANSLATE_NOOP("Checks", "Choose Свойство, Классификация, Состояние, Позиция or Принадлежность.")},
    {C::PredicateClassificationArity, "predicate.classification-arity", E,
     QT_TRANSLATE_NOOP("Checks", "The classification predicate has %1 slots; classification relates two terms."),
     QT_TRANSLATE_NOOP("Checks", "Give it two slots: the subclass and the class.")},

    {C::PropMissingPredicate, "prop.missing-predicate", E,
     QT_TRANSLATE_NOOP("Checks", "The prop's predicate %1 is not a live predicate."),
     QT_TRANSLATE_NOOP("Checks", "Delete the prop, or restore the predicate.")},
    {C::PropMixedPredicates, "prop.mixed-predicates", E,
     QT_TRANSLATE_NOOP("Checks", "The prop's rows name different predicates: %1."),
     QT_TRANSLATE_NOOP("Checks", "Make every row of the prop name one predicate.")},
    {C::PropArity, "prop.arity", E, QT_TRANSLATE_NOOP("Checks", "The prop has %1 terms, but %2 has %3 slots."),
     QT_TRANSLATE_NOOP("Checks", "Add or remove terms.")},
    {C::PropSlotNumbering, "prop.slot-numbering", E,
     QT_TRANSLATE_NOOP("Checks", "The prop's rows are numbered %1; expected 1 to %2."), QT_TRANSLATE_NOOP("Checks", "Renumber the rows.")},
    {C::PropMissingTerm, "prop.missing-term", E, QT_TRANSLATE_NOOP("Checks", "Slot %1 names %2, which is not a live term."),
     QT_TRANSLATE_NOOP("Checks", "Choose a live term.")},
    {C::PropSlotType, "prop.slot-type", E, QT_TRANSLATE_NOOP("Checks", "Slot %1 holds %2, which is not a %3."),
     QT_TRANSLATE_NOOP("Checks", "Choose a term of type %3, or classify %2 under %3.")},
    {C::PropDuplicate, "prop.duplicate", W,
     QT_TRANSLATE_NOOP("Checks", "The same predicate with the same terms is also stored as prop %1."),
     QT_TRANSLATE_NOOP("Checks", "Keep one of them and move its group validities to it.")},
    {C::PropNoGroup, "prop.no-group", W,
     QT_TRANSLATE_NOOP("Checks", "The prop is in no group, so it is false in every context."),
     QT_TRANSLATE_NOOP("Checks", "Add it to a group with a validity, or delete it.")},

    {C::GroupValidityRange, "group.validity-range", E,
     QT_TRANSLATE_NOOP("Checks", "%1 has validity %2; a validity is 0 to 100."), QT_TRANSLATE_NOOP("Checks", "Set a validity from 0 to 100.")},
    {C::GroupDuplicateMember, "group.duplicate-member", E, QT_TRANSLATE_NOOP("Checks", "%1 is in the group %2 times."),
     QT_TRANSLATE_NOOP("Checks", "Keep one of its rows.")},
    {C::GroupMissingProp, "group.missing-prop", E,
     QT_TRANSLATE_NOOP("Checks", "A membership names prop %1, which does not exist."), QT_TRANSLATE_NOOP("Checks", "Remove the membership.")},
    {C::GroupConflictingStates, "group.conflicting-states", W,
     QT_TRANSLATE_NOOP("Checks", "%1 and %2 are both facts here: two different states of %3."),
     QT_TRANSLATE_NOOP("Checks", "Lower the validity of one of them, or move it to another group.")},

    {C::RuleEmptyName, "rule.empty-name", E, QT_TRANSLATE_NOOP("Checks", "The rule has an empty name."), QT_TRANSLATE_NOOP("Checks", "Give it a name.")},
    {C::RuleDuplicateName, "rule.duplicate-name", E,
     QT_TRANSLATE_NOOP("Checks", "Another live rule has the same name «%1» (ID %2)."), QT_TRANSLATE_NOOP("Checks", "Rename one of them.")},
    {C::RuleDescTooLong, "rule.desc-too-long", E,
     QT_TRANSLATE_NOOP("Checks", "The description has %1 characters; the robot's database allows 255."),
     QT_TRANSLATE_NOOP("Checks", "Shorten it to 255 characters.")},
    {C::RuleUnknownType, "rule.unknown-type", E, QT_TRANSLATE_NOOP("Checks", "TypeID %1 is not a rule type."),
     QT_TRANSLATE_NOOP("Checks", "Choose Логика, Действие or Событие.")},
    {C::RuleParamCount, "rule.param-count", E, QT_TRANSLATE_NOOP("Checks", "ParamCount is %1, but the rule has %2 parameters."),
     QT_TRANSLATE_NOOP("Checks", "Make ParamCount the number of parameters.")},
    {C::RuleParamNumbering, "rule.param-numbering", E,
     QT_TRANSLATE_NOOP("Checks", "The parameters are numbered %1; expected 1 to %2."),
     QT_TRANSLATE_NOOP("Checks", "Renumber the parameters.")},
    {C::RuleVarName, "rule.var-name", E,
     QT_TRANSLATE_NOOP("Checks", "Parameter %1 is named «%2»; a variable's name starts with ?."), QT_TRANSLATE_NOOP("Checks", "Rename it «?%2».")},
    {C::RuleDuplicateVar, "rule.duplicate-var", E, QT_TRANSLATE_NOOP("Checks", "Parameters %2 are all named %1."),
     QT_TRANSLATE_NOOP("Checks", "Rename all but one of them.")},
    {C::RuleMissingTerm, "rule.missing-term", E, QT_TRANSLATE_NOOP("Checks", "The rule names %1, which is not a live term."),
     QT_TRANSLATE_NOOP("Checks", "Choose a live term.")},
    {C::RuleMissingPredicate, "rule.missing-predicate", E,
     QT_TRANSLATE_NOOP("Checks", "The statement's predicate %1 is not a live predicate."), QT_TRANSLATE_NOOP("Checks", "Choose a live predicate.")},
    {C::RuleStatementArity, "rule.statement-arity", E,
     QT_TRANSLATE_NOOP("Checks", "The statement gives %1 %2 terms in slots %3; the predicate has %4 slots."),
     QT_TRANSLATE_NOOP("Checks", "Give one term per slot.")},
    {C::RuleUndeclaredVar, "rule.undeclared-var", E,
     QT_TRANSLATE_NOOP("Checks", "The precondition uses %1, which is not a parameter."), QT_TRANSLATE_NOOP("Checks", "Declare %1 in the parameters.")},
    {C::RuleEffectVarNotParam, "rule.effect-var-not-param", E,
     QT_TRANSLATE_NOOP("Checks", "The effect uses %1, which is not a parameter, so the effect cannot be grounded."),
     QT_TRANSLATE_NOOP("Checks", "Declare %1 in the parameters, or use a constant.")},
    {C::RuleVarTypeMismatch, "rule.var-type-mismatch", E,
     QT_TRANSLATE_NOOP("Checks", "The statement types %1 as %2, but the parameter is a %3."),
     QT_TRANSLATE_NOOP("Checks", "Make them agree: declare %1 as %2 in the parameters, or write %3 %1 in the statement.")},
    {C::RuleConstantSlotType, "rule.constant-slot-type", E,
     QT_TRANSLATE_NOOP("Checks", "The constant %1 in slot %2 of %3 is not a %4."), QT_TRANSLATE_NOOP("Checks", "Choose a term of type %4.")},
    {C::RuleVarSlotType, "rule.var-slot-type", E,
     QT_TRANSLATE_NOOP("Checks", "%1 is a %2, but slot %3 of %4 takes a %5, and the two types have no term in common: no "
       "binding can fit."),
     QT_TRANSLATE_NOOP("Checks", "Change the type of %1, or the statement.")},
    {C::RuleVarSlotPartial, "rule.var-slot-partial", W,
     QT_TRANSLATE_NOOP("Checks", "%1 is a %2, but slot %3 of %4 takes a %5: only some bindings of %1 fit."),
     QT_TRANSLATE_NOOP("Checks", "Narrow the type of %1 to %5.")},
    {C::RuleUnusedParam, "rule.unused-param", W, QT_TRANSLATE_NOOP("Checks", "Parameter %1 is used in no statement."),
     QT_TRANSLATE_NOOP("Checks", "Use it, or remove it.")},
    {C::RuleThresholdRange, "rule.threshold-range", E,
     QT_TRANSLATE_NOOP("Checks", "The threshold is %1; a threshold is 0 to 100."), QT_TRANSLATE_NOOP("Checks", "Set it from 0 to 100.")},
    {C::RuleProbabilityRange, "rule.probability-range", E,
     QT_TRANSLATE_NOOP("Checks", "The probability is %1; a probability is 0 to 100."), QT_TRANSLATE_NOOP("Checks", "Set it from 0 to 100.")},
    {C::RuleEventWithoutProbability, "rule.event-without-probability", W,
     QT_TRANSLATE_NOOP("Checks", "The event has no probability, so the simulator never fires it."),
     QT_TRANSLATE_NOOP("Checks", "Give it a probability.")},
    {C::RuleProbabilityNotEvent, "rule.probability-not-event", W,
     QT_TRANSLATE_NOOP("Checks", "The rule has probability %1, but only events use one."),
     QT_TRANSLATE_NOOP("Checks", "Remove the probability, or make the rule an event.")},
    {C::RuleNeverApplicable, "rule.never-applicable", W,
     QT_TRANSLATE_NOOP("Checks", "Precondition %1 (%2) can never hold: no group has a fitting prop with validity %3 or "
       "more, and no rule's Effect+ makes one."),
     QT_TRANSLATE_NOOP("Checks", "Add the missing facts to a group, or fix the precondition.")},

    {C::ScriptEmptyName, "script.empty-name", E, QT_TRANSLATE_NOOP("Checks", "The script has an empty name."),
     QT_TRANSLATE_NOOP("Checks", "Give it a name.")},
    {C::ScriptDuplicateName, "script.duplicate-name", E,
     QT_TRANSLATE_NOOP("Checks", "Another live script has the same name «%1» (ID %2)."), QT_TRANSLATE_NOOP("Checks", "Rename one of them.")},
    {C::ScriptDescTooLong, "script.desc-too-long", E,
     QT_TRANSLATE_NOOP("Checks", "The description has %1 characters; the robot's database allows 255."),
     QT_TRANSLATE_NOOP("Checks", "Shorten it to 255 characters.")},
    {C::ScriptStepCount, "script.step-count", E, QT_TRANSLATE_NOOP("Checks", "StepCount is %1, but the script has %2 steps."),
     QT_TRANSLATE_NOOP("Checks", "Make StepCount the number of steps.")},
    {C::ScriptStepNumbering, "script.step-numbering", E,
     QT_TRANSLATE_NOOP("Checks", "The step numbers %1 do not fit the steps 1 to %2."), QT_TRANSLATE_NOOP("Checks", "Renumber the steps.")},
    {C::ScriptStepMissing, "script.step-missing", E,
     QT_TRANSLATE_NOOP("Checks", "Step %1 names %2, which is not a live rule or script."),
     QT_TRANSLATE_NOOP("Checks", "Choose a live Action rule or script.")},
    {C::ScriptStepNotAction, "script.step-not-action", E,
     QT_TRANSLATE_NOOP("Checks", "Step %1 names %2, which is not an Action rule; only actions are plan steps."),
     QT_TRANSLATE_NOOP("Checks", "Choose an Action rule.")},
    {C::ScriptStepTermCount, "script.step-term-count", E,
     QT_TRANSLATE_NOOP("Checks", "Step %1 gives %2 %3 terms, but it has %4 parameters."), QT_TRANSLATE_NOOP("Checks", "Give one term per parameter.")},
    {C::ScriptStepTermType, "script.step-term-type", E,
     QT_TRANSLATE_NOOP("Checks", "Step %1 binds parameter %2 to %3, which does not fit %4."),
     QT_TRANSLATE_NOOP("Checks", "Choose a term of type %4, or classify %3 under %4.")},
    {C::ScriptStepFixedParam, "script.step-fixed-param", E,
     QT_TRANSLATE_NOOP("Checks", "Step %1 binds parameter %2 to %3, but the rule fixes that parameter to %4."),
     QT_TRANSLATE_NOOP("Checks", "Write %4 there.")},
    {C::ScriptMissingTerm, "script.missing-term", E,
     QT_TRANSLATE_NOOP("Checks", "Step %1 names %2, which is not a live term."), QT_TRANSLATE_NOOP("Checks", "Choose a live term.")},
    {C::ScriptSubscriptCycle, "script.subscript-cycle", E,
     QT_TRANSLATE_NOOP("Checks", "The script calls itself through sub-scripts: %1."),
     QT_TRANSLATE_NOOP("Checks", "Remove one of the sub-script steps on the cycle.")},
    {C::ScriptConditionMissingProp, "script.condition-missing-prop", E,
     QT_TRANSLATE_NOOP("Checks", "The facts of step %1 name prop %2, which is not a live prop."),
     QT_TRANSLATE_NOOP("Checks", "Remove the fact, or restore the prop.")},
    {C::ScriptControlInEmpty, "script.control-in-empty", E,
     QT_TRANSLATE_NOOP("Checks", "The script has no steps, but its precondition marks %1 as a control fact."),
     QT_TRANSLATE_NOOP("Checks", "Clear the control mark, or add steps.")},

    {C::TaskContextMissingGroup, "task.context-missing-group", E,
     QT_TRANSLATE_NOOP("Checks", "The context names group %1, which is not a live group."),
     QT_TRANSLATE_NOOP("Checks", "Remove it from the context.")},
    {C::TaskGoalMissing, "task.goal-missing", E, QT_TRANSLATE_NOOP("Checks", "Goal %1 names prop %2, which is not a live prop."),
     QT_TRANSLATE_NOOP("Checks", "Remove the goal.")},
    {C::TaskGoalMissingPredicate, "task.goal-missing-predicate", E,
     QT_TRANSLATE_NOOP("Checks", "Goal %1 uses the predicate %2, which is not a live predicate."),
     QT_TRANSLATE_NOOP("Checks", "Choose a live predicate.")},
    {C::TaskGoalMissingTerm, "task.goal-missing-term", E,
     QT_TRANSLATE_NOOP("Checks", "Goal %1 names %2, which is not a live term."), QT_TRANSLATE_NOOP("Checks", "Choose a live term.")},
    {C::TaskGoalArity, "task.goal-arity", E,
     QT_TRANSLATE_NOOP("Checks", "Goal %1 (%2) has %3 terms, but its predicate has %4 slots."), QT_TRANSLATE_NOOP("Checks", "Add or remove terms.")},

    {C::ModelNoRoot, "model.no-root", E,
     QT_TRANSLATE_NOOP("Checks", "There is no live term Терм, the root of the classification."),
     QT_TRANSLATE_NOOP("Checks", "Create the term Терм, or restore it.")},
    {C::ModelDuplicateKey, "model.duplicate-key", E,
     QT_TRANSLATE_NOOP("Checks", "Table %1 has more than one row with the key %2; only the last one is checked."),
     QT_TRANSLATE_NOOP("Checks", "Delete one of the rows.")},
};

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
