<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US" sourcelanguage="en_US">
<context>
    <name>Checks</name>
    <message>
        <source>the model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>term %1 (missing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (deleted)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>prop %1 (missing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rule %1 (missing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script %1 (missing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The term has an empty name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Give it a name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Another live term has the same name «%1» (ID %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename one of them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename it «%1».</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The description has %1 characters; the robot&apos;s database allows 255.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shorten it to 255 characters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The term is on a classification cycle: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove one of the ЭТО props on the cycle.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TermTypes disagree with the classification props: ancestors missing: %1; extra: %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Edit the term&apos;s superclasses in Sema, or export: export --robot recomputes TermTypes.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The term has the same volume as %1: it takes part in the same predicates and props in the same places, so the robot cannot tell them apart.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a prop that tells them apart, or merge them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The predicate has an empty name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Another live predicate has the same name «%1» (ID %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The name is not in upper case.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TermCount is %1, but the template has %2 slots.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make TermCount the number of slots.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The slots are numbered %1; expected 1 to %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Renumber the slots.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slot %1 names %2, which is not a live term.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a live type-term.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slot %1 holds %2, a constant term (it has no subclasses); predicates relate type-terms.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use the constant&apos;s type, or add subclasses to %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TypeID %1 is not a predicate type.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose Свойство, Классификация, Состояние, Позиция or Принадлежность.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The classification predicate has %1 slots; classification relates two terms.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Give it two slots: the subclass and the class.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The prop&apos;s predicate %1 is not a live predicate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the prop, or restore the predicate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The prop&apos;s rows name different predicates: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make every row of the prop name one predicate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The prop has %1 terms, but %2 has %3 slots.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add or remove terms.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The prop&apos;s rows are numbered %1; expected 1 to %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Renumber the rows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a live term.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slot %1 holds %2, which is not a %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a term of type %3, or classify %2 under %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The same predicate with the same terms is also stored as prop %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep one of them and move its group validities to it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The prop is in no group, so it is false in every context.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add it to a group with a validity, or delete it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has validity %2; a validity is 0 to 100.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set a validity from 0 to 100.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is in the group %2 times.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Keep one of its rows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A membership names prop %1, which does not exist.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the membership.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 and %2 are both facts here: two different states of %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lower the validity of one of them, or move it to another group.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rule has an empty name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Another live rule has the same name «%1» (ID %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TypeID %1 is not a rule type.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose Логика, Действие or Событие.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ParamCount is %1, but the rule has %2 parameters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make ParamCount the number of parameters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The parameters are numbered %1; expected 1 to %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Renumber the parameters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter %1 is named «%2»; a variable&apos;s name starts with ?.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename it «?%2».</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters %2 are all named %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename all but one of them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rule names %1, which is not a live term.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The statement&apos;s predicate %1 is not a live predicate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a live predicate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The statement gives %1 %2 terms in slots %3; the predicate has %4 slots.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Give one term per slot.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The precondition uses %1, which is not a parameter.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Declare %1 in the parameters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The effect uses %1, which is not a parameter, so the effect cannot be grounded.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Declare %1 in the parameters, or use a constant.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The statement types %1 as %2, but the parameter is a %3.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The constant %1 in slot %2 of %3 is not a %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a term of type %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is a %2, but slot %3 of %4 takes a %5, and the two types have no term in common: no binding can fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change the type of %1, or the statement.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is a %2, but slot %3 of %4 takes a %5: only some bindings of %1 fit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Narrow the type of %1 to %5.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter %1 is used in no statement.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Use it, or remove it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The threshold is %1; a threshold is 0 to 100.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set it from 0 to 100.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The probability is %1; a probability is 0 to 100.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The event has no probability, so the simulator never fires it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Give it a probability.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rule has probability %1, but only events use one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the probability, or make the rule an event.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Precondition %1 (%2) can never hold: no group has a fitting prop with validity %3 or more, and no rule&apos;s Effect+ makes one.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add the missing facts to a group, or fix the precondition.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The script has an empty name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Another live script has the same name «%1» (ID %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>StepCount is %1, but the script has %2 steps.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make StepCount the number of steps.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The step numbers %1 do not fit the steps 1 to %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Renumber the steps.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 names %2, which is not a live rule or script.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a live Action rule or script.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 names %2, which is not an Action rule; only actions are plan steps.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose an Action rule.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 gives %2 %3 terms, but it has %4 parameters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Give one term per parameter.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 binds parameter %2 to %3, which does not fit %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 names %2, which is not a live term.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The script calls itself through sub-scripts: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove one of the sub-script steps on the cycle.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The facts of step %1 name prop %2, which is not a live prop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the fact, or restore the prop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The script has no steps, but its precondition marks %1 as a control fact.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Clear the control mark, or add steps.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The context names group %1, which is not a live group.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove it from the context.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal %1 names prop %2, which is not a live prop.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the goal.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal %1 uses the predicate %2, which is not a live predicate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal %1 names %2, which is not a live term.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal %1 (%2) has %3 terms, but its predicate has %4 slots.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no live term Терм, the root of the classification.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create the term Терм, or restore it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table %1 has more than one row with the key %2; only the last one is checked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete one of the rows.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fix: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n error</numerusform>
            <numerusform>%n errors</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n warning</numerusform>
            <numerusform>%n warnings</numerusform>
        </translation>
    </message>
    <message>
        <source>The term has no superclass, so neither it nor the terms below it are under %1: no slot or parameter accepts them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a superclass: «%2» это %1, or это a type below %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make them agree: declare %1 as %2 in the parameters, or write %3 %1 in the statement.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a term of type %4, or classify %3 under %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 binds parameter %2 to %3, but the rule fixes that parameter to %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write %4 there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slot %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>prop %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>parameter %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>precondition %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>effect+ %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>effect- %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>precondition, prop %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step %1, prop %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>context %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>goal %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>key</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the robot itself</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The name has white space or control characters; names are words joined by hyphens.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ID %1 (missing)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the check was cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>and %n more</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
</context>
<context>
    <name>ElementText</name>
    <message>
        <source>ID %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type-term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Constant-term</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n subclass(es)</source>
        <translation>
            <numerusform>%n subclass</numerusform>
            <numerusform>%n subclasses</numerusform>
        </translation>
    </message>
    <message>
        <source>Predicate</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n slot(s)</source>
        <translation>
            <numerusform>%n slot</numerusform>
            <numerusform>%n slots</numerusform>
        </translation>
    </message>
    <message>
        <source>Group of props</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n prop(s)</source>
        <translation>
            <numerusform>%n prop</numerusform>
            <numerusform>%n props</numerusform>
        </translation>
    </message>
    <message>
        <source>Logic rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Event rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reflex (an action with no effects)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>threshold %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>probability %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Script (stored plan)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n step(s)</source>
        <translation>
            <numerusform>%n step</numerusform>
            <numerusform>%n steps</numerusform>
        </translation>
    </message>
    <message>
        <source>Task</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expects a plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expects no plan</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Loader</name>
    <message>
        <source>term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>term &apos;%1&apos; is already defined differently: here &quot;%2&quot;, %3 &quot;%4&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown predicate type &apos;%1&apos; (expected Свойство, Классификация, Состояние, Позиция or Принадлежность)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicate &apos;%1&apos; is defined differently at %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicate &apos;%1&apos; is already defined differently (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicate &apos;%1&apos; has no slots (expected at least one type-term)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>classification predicate &apos;%1&apos; has %2 slots (expected 2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>group &apos;%1&apos; is already described differently: here &quot;%2&quot;, %3 &quot;%4&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;это&apos; needs a classification predicate such as ЭТО in the model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 takes %2 terms, found %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>internal: classification prop %1 was not created first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; does not fit slot %2 of %3 (expected %4 or a term below it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this prop is already in group &apos;%1&apos; at %2 with validity %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this prop has validity %1 in group &apos;%2&apos; of %3; here %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: not valid UTF-8 text (the notation is UTF-8)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>parameter %1 is declared twice in rule &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>variable %1 is not a parameter of rule &apos;%2&apos; and has no type here (expected Type %1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rule &apos;%1&apos; is defined differently at %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rule &apos;%1&apos; is already defined differently (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step %1 found where step %2 was expected (steps are numbered 1, 2, …)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not an Action rule (a plan step is an action or a sub-plan)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1 takes %n term(s) (its parameters), found %2</source>
        <translation>
            <numerusform>%1 takes %n term (its parameters), found %2</numerusform>
            <numerusform>%1 takes %n terms (its parameters), found %2</numerusform>
        </translation>
    </message>
    <message>
        <source>plan &apos;%1&apos; is defined differently at %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plan &apos;%1&apos; is already defined differently (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>task &apos;%1&apos; is defined differently at %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>task &apos;%1&apos; is already defined differently (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>task</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>line %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 in %2 (%3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 &apos;%2&apos; is described differently at %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>in the model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>in the model or in this file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown term &apos;%1&apos; (expected a term defined %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown predicate &apos;%1&apos; (expected a predicate defined %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown group &apos;%1&apos; (expected a group defined %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown plan &apos;%1&apos; (expected a plan defined %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown action &apos;%1&apos; (expected an Action rule defined %2)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Model</name>
    <message>
        <source>the description of %1 &apos;%2&apos; has %3 characters (at most %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of &apos;%2&apos; is %3 (expected 0..100)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no %1 with ID %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no deleted %1 with ID %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete %1 %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restore %1 %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a %1 named &apos;%2&apos; already exists (ID %3); rename it first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicate &apos;%1&apos; has unknown type %2 (expected one of the PredicateTypes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicate &apos;%1&apos; has no slots (expected at least one term)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slot %1 of predicate &apos;%2&apos; names no term (ID %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>classification predicate &apos;%1&apos; has %2 slots (expected 2: subclass, superclass)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a predicate named &apos;%1&apos; already exists (ID %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create predicate %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no predicate with ID %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change predicate %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>predicate &apos;%1&apos; has %n props; its classification type cannot change while it has props</source>
        <translation>
            <numerusform>predicate &apos;%1&apos; has %n prop; its classification type cannot change while it has props</numerusform>
            <numerusform>predicate &apos;%1&apos; has %n props; its classification type cannot change while it has props</numerusform>
        </translation>
    </message>
    <message>
        <source>%1 has %2 terms; the predicate would have %3 slots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; would not fit slot %3 (%4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicate %1 is used by rule %2; remove that use first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicate %1 still has props; delete them first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 takes %2 terms, not %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slot %1 of %2 names no term (ID %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: &apos;%2&apos; does not fit slot %3 (expected %4 or a term below it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 already exists (prop %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no prop with ID %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change %1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is used by %2; remove that use first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no deleted prop with ID %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restore %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create group %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a group named &apos;%1&apos; already exists (ID %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no group with ID %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change group %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>group %1 is the context of task %2; remove that use first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>validity %1 is out of range (expected 0..100)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set validity of %1 in %2 to %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove %1 from %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is not in group %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rule &apos;%1&apos; has unknown type %2 (expected Логика, Действие or Событие)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the probability</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>parameter %1 of rule &apos;%2&apos; names no term (ID %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rule &apos;%1&apos; declares parameter %2 twice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rule &apos;%1&apos; names no predicate (ID %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rule &apos;%1&apos;: %2 takes %3 terms, not %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rule &apos;%1&apos;: %2 names no term (ID %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rule &apos;%1&apos;: a variable of %2 has no name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a rule named &apos;%1&apos; already exists (ID %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create rule %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no rule with ID %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change rule %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rule %1 is a step of script %2; remove that step first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script &apos;%1&apos;, step %2: no prop with ID %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script &apos;%1&apos;, step %2: %3 is listed twice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script &apos;%1&apos;, step %2: no script with ID %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script &apos;%1&apos;, step %2: no rule with ID %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script &apos;%1&apos;, step %2: no term with ID %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a script named &apos;%1&apos; already exists (ID %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create script %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no script with ID %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change script %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script %1 is a step of script %2; remove that step first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Task</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>task</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>task &apos;%1&apos;: no group with ID %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>task &apos;%1&apos;: no prop with ID %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the minimum validity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the minimum success rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>task &apos;%1&apos;: at most %2 steps (expected 0 or more)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>task &apos;%1&apos;: %2 runs (expected 1 or more)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a task named &apos;%1&apos; already exists (ID %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create task %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no task with ID %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change task %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the model is open read-only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: a database in the paper&apos;s schema from another tool; save it as a Sema model before editing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: cannot read table %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 name is empty (expected a name such as Шкаф-Платяной)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 name &apos;%2&apos; contains a line break</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a term named &apos;%1&apos; already exists (ID %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create term %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no term with ID %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename term %1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Describe term %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicate %1 (slot %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rule %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script %1 (step %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>task %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source> and %n more</source>
        <translation>
            <numerusform> and %n more</numerusform>
            <numerusform> and %n more</numerusform>
        </translation>
    </message>
    <message>
        <source>&apos;%1&apos; is the root of the classification and cannot be deleted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete term %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>term &apos;%1&apos; is used by %2; remove those uses first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>term &apos;%1&apos; appears in %2, used by %3; remove those uses first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no deleted term with ID %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restore term %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a term named &apos;%1&apos; already exists (ID %2); rename it first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the model has no classification predicate (such as ЭТО)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add superclass %1 → %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no such terms: %1, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove superclass %1 → %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is used by %2; remove those uses first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; is not a direct superclass of &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; это &apos;%2&apos; would make a classification cycle: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>classification cycle: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script &apos;%1&apos;, step %2: %3 is not an Action rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script &apos;%1&apos;, step %2: %3 takes %4 terms, not %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change term %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>You (%1) may only read the model “%2” on %3: your role has no privilege to write it (ask the server&apos;s administrator for %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>change #%1 “%2” cannot be reverted: a bulk load is recorded without its rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Revert “%1”</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>prop %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot revert change #%1 “%2”: %3; nothing was changed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2 would be named “%3”, which %1 %4 is named now</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2 names %3 %4, which has been deleted since</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>prop %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 would be there twice (prop %2 is now)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>it would delete %1 %2, which %3 still use</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>another client changed the element</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 changed the element at %2 (“%3”)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 since you began editing its text, so “%3” was not made; nothing was changed. Apply again to replace it with your text, or Revert to see it</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Notation</name>
    <message>
        <source>a quoted string</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the end of the file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>found %1, expected %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the section opened at line %1 is not closed; &apos;)&apos; assumed before %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;)&apos; closing the section opened at line %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a fact such as _НАХОДИТСЯ-В_(Стол, Кабинет)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the superclass after &apos;это&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;(&apos; after the predicate name %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;,&apos; or &apos;)&apos; in the terms of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a validity 0..100 after &apos;:&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a validity 0..100</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a term name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;%1&apos; starts a second term on the line of &apos;%2&apos;; a name with spaces is written in quotes (&quot;%2 %1&quot;)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a superclass after &apos;это&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a predicate type (Свойство, Классификация, Состояние, Позиция, Принадлежность)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a predicate name after its type</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;(&apos; and the slots of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a slot type-term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;,&apos; or &apos;)&apos; in the slots of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a group name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a prop without validity (props in no group have none)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;(&apos; and a section</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;:&apos; after the section name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the rule&apos;s name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the parameter&apos;s type before %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a parameter: Type ?name, or a constant term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a statement such as _НАХОДИТСЯ-В_(Объект ?r, Помещение ?x)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;(&apos; after %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a term, or Type ?variable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;,&apos; or &apos;)&apos; in %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a number 0..100</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a quoted description</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a rule section (Параметры, Предусловие, Эффект+, Эффект-, Порог, Вероятность, Описание)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the plan&apos;s name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the sub-plan&apos;s name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>an action such as Движение-РБ-в_от_до_(…), or План: Name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&apos;(&apos; and the terms of action %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a plan section (Предусловие, a step number, Описание)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the task&apos;s name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>план or нет-плана</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a number of steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a success rate in percent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a number of runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a task section (Контекст, Цель, Ожидание, Макс-шагов, Мин-достоверность, Мин-успех, Прогонов, Описание)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a section header (Термы:, Предикаты:, Группа:, Высказывания:, Логика:, Действие:, Событие:, План:, Задача:)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a section header such as Термы: or Действие:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the next section header or the end of the file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the end of the fact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a term definition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a predicate definition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>props in no group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a task</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>predicate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>task</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n terms</source>
        <translation>
            <numerusform>%n term</numerusform>
            <numerusform>%n terms</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n predicates</source>
        <translation>
            <numerusform>%n predicate</numerusform>
            <numerusform>%n predicates</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n groups</source>
        <translation>
            <numerusform>%n group</numerusform>
            <numerusform>%n groups</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n rules</source>
        <translation>
            <numerusform>%n rule</numerusform>
            <numerusform>%n rules</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n scripts</source>
        <translation>
            <numerusform>%n script</numerusform>
            <numerusform>%n scripts</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n tasks</source>
        <translation>
            <numerusform>%n task</numerusform>
            <numerusform>%n tasks</numerusform>
        </translation>
    </message>
    <message>
        <source>expected exactly one %1 here, found none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected exactly one %1 here, found %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>PlanGraph</name>
    <message>
        <source>Context</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>validity %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>probability %1%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the goal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>goal reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>… %n more</source>
        <translation>
            <numerusform>… %n more</numerusform>
            <numerusform>… %n more</numerusform>
        </translation>
    </message>
    <message>
        <source>Facts, level %1: %2 of %3 shown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the goals first appear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the graph levels off</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Actions, level %1: %2 of %3 shown</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>PlanPanel</name>
    <message>
        <source>The model could not be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n step(s) in %1 parallel step(s), validity %2</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source> · %1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No plan within the level limit.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No plan: %1 can never hold in this context.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No plan: each goal can be reached, but never all together (the graph levels off at level %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No plan: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Planner</name>
    <message>
        <source>Rule «%1»: %2 is not one of its parameters; the planner leaves the rule out (see sema-cli check)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A derived fact has more than %1 derivations; the planner uses the first %1 of them, and may miss a plan that needs another</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>grounding stopped: more than %1 bindings, the last from rule %2 (a rule whose parameters its preconditions do not tie to facts ranges over every term of their types)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Simulation</name>
    <message>
        <source>false</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the Script %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the planner&apos;s plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>before</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>during</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>after</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plan %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plan %1, step %2, %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nothing changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>assumption %1 : %2 is %3 in this world</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>true</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the Monitor hands over %1: %2 step(s), validity %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no plan: %1 can never hold from what the Monitor believes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no plan from what the Monitor believes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>check %1%2: true</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>check %1%2: FALSE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>injected fault: %1 becomes false (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>sensor reading: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reflex %1 fires: the robot stops, then goes on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>event %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>done %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>UNFORESEEN SITUATION: %1 is false before the step; the agent stops</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>UNFORESEEN SITUATION: control fact %1 became false during the step; the agent stops</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>UNFORESEEN SITUATION: the action cannot be finished, its precondition %1 became false during the step (the plan does not watch it: it is not a control fact)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>UNFORESEEN SITUATION: the action cannot be done, its precondition %1 is false (the plan does not list it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>UNFORESEEN SITUATION: after the last step the goal %1 is false</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the Monitor believes %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>nothing new</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (event %1 explains it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>replan %1 from what the Monitor believes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the Monitor has replanned %1 time(s), its limit: the goal is not reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the goal holds: %1 step(s) done, %2 replan(s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal reached: %1 step(s), %2 replan(s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No plan: the goal cannot be reached in this context.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal not reached: after %1 step(s) and %2 replan(s) no plan leads to it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal not reached: the replan limit was hit after %1 step(s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed %1; context %2; goal %3
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>all %1 assumption(s) of the context are true in this world</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 assumption(s) are true in this world; false: %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 run(s), seeds %2–%3: %4 reached the goal (%5%)
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean steps %1, mean replans %2; no plan in %3, replan limit in %4; %5 ms
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancelled before all runs were done.
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No fact was ever found false.
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Facts found false, most often first (failures, runs, of them not reached, validity in the context):
</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Event «%1» has no probability: the simulation never fires it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The sensor reading %1 at step %2, %3, was never made: the run did not get there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fault %1 at step %2, %3, was never injected: the run did not get there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>UNFORESEEN SITUATION: %1 is false at the end of the plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>checks true: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>SimulationView</name>
    <message>
        <source>The model could not be opened: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal %1 in the context %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Tasks</name>
    <message>
        <source>its goal names prop %1, which the model no longer has</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected no plan, but there is one of %1 step(s), validity %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a plan, but there is none: the goals are never reached together</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a plan, but there is none: %1 can never hold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected at most %1 step(s), the plan has %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected validity at least %1, the plan has %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected success in at least %1% of %2 runs, got %3%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected success in at least %1% of %2 runs, got %3%; most often false: %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no plan, as expected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>plan of %1 step(s), validity %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, success %1% of %2 runs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 passed, %2 failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>expected a plan, but %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Validator</name>
    <message>
        <source>step %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no plan &apos;%2&apos; among the model&apos;s scripts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: no Action rule &apos;%2&apos; in the model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: unknown term &apos;%2&apos;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the sub-plans nest too deep (a plan that contains itself?)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (plan %2, precondition)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (plan %2, step %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: expected exactly one plan (План: …), found %2 plan(s) and %3 other element(s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: the plan checks %2 here, but it is false at this point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>precondition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 takes %3 term(s), the plan gives %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: parameter %2 of %3 is the constant %4, the plan gives %5</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 does not fit parameter %3 of %4 (expected a term below %5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: rule %2 cannot be read (see sema-cli check)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: precondition %2 of %3 does not hold: %4 made it false</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: precondition %2 of %3 does not hold: no group of the context holds it, and no earlier step adds it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: precondition %2 of %3 has validity %4, below the rule&apos;s threshold %5</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>WhyNot</name>
    <message numerus="yes">
        <source>%1 takes %n parameter(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>, %n term(s) given</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>%1 cannot be read (see sema-cli check)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>holds: %1, validity %2 (threshold %3)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>missing: %1 never holds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>missing: %1 does not hold (no validity in this state)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>below the threshold: %1 reaches at most validity %2 &lt; threshold %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>below the threshold: %1 has validity %2 &lt; threshold %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>type mismatch: parameter %1 of %2 is the constant %3, not %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>type mismatch: %1 does not fit parameter %2 of %3 (expected a term below %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (threshold %2): applies in %3 of %4 binding(s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only the first %1 bindings were judged one by one; the number that apply is exact.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The %1 most promising (fewest failing preconditions first):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: applies, its Effect+ facts get validity %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1: does not apply, %n failure(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>derives %1: validity %2 in this state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>derives %1: false in this state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(explained above)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no Action or Logic rule adds it</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n binding(s) of the rules that add it, none with validity %1; the most promising:</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>applies, but gives it validity %1 &lt; %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>missing: %1: no group of the context holds it, and no action changes it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>below the threshold: %1 has validity %2 &lt; threshold %3, and no action changes it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal threshold %1; the relaxed planning graph levels off at level %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: holds already, validity %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: reachable at level %2 of the relaxed planning graph, validity %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: unreachable: it reaches at most validity %2 &lt; %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: unreachable: it never holds</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>The editor of the RB-2 robot&apos;s semantic model.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model file to open.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::ChangeHistoryWidget</name>
    <message>
        <source>No element shown.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This database keeps no change history.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1
A bulk load: recorded without its rows, so it cannot be reverted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Latest %1 of %2 changes</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n change(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Current element only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show only the changes of the element shown in the editor</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Revert Change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo the selected change as a new edit; refused if a later change touched the same rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Who</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>When</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::ClassGraphWidget</name>
    <message numerus="yes">
        <source>… %n more</source>
        <translation>
            <numerusform>… %n more</numerusform>
            <numerusform>… %n more</numerusform>
        </translation>
    </message>
    <message>
        <source>Depth:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many levels of superclasses and subclasses to show</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export SVG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the graph as an SVG file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export PNG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the graph as a PNG image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The graph could not be drawn.
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>classification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a term, a predicate or a rule to see its place in the classification</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::Document</name>
    <message>
        <source>This database is in the paper&apos;s schema, written by another tool. Sema shows it as it is; save it as a Sema model to edit it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>You may not write to this file (or to its folder, where SQLite keeps its journal), so it is open read-only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sema model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the paper&apos;s robot schema (from another tool, or an older Sema)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This file holds triggers or views that Sema does not make (%1). They would run on every edit, so it is open read-only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This model was made by an older Sema and could not be brought up to date for editing (%1), so it is open read-only. Open it again to retry.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::ElementEditor</name>
    <message>
        <source>New predicate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New task</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write it in the paper&apos;s notation; Ctrl+Enter creates it.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::FactList</name>
    <message>
        <source>No facts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add Fact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>control</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A control fact (* in the notation): also watched during the next step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove this fact</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::FactPicker</name>
    <message>
        <source>Add</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicate: type its name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fact&apos;s predicate; its slots appear next to it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slot %1: %2 or a term below it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the fact&apos;s predicate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no predicate “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 has no slots: no fact can state it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slot %1 (%2): %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::Graphviz</name>
    <message>
        <source>Graphviz could not start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Graphviz could not read the graph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Graphviz could not lay out the graph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Graphviz could not render the graph as SVG</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::GroupForm</name>
    <message>
        <source>Set for Selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove from Group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter by predicate or term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>100: a fact; 0: false; in between: an assumption</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Description:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Validity:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add to Group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A fact to add, with the validity chosen above</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Set validity of %n prop(s) in %1 to %2</source>
        <translation>
            <numerusform>Set validity of %n prop in %1 to %2</numerusform>
            <numerusform>Set validity of %n props in %1 to %2</numerusform>
        </translation>
    </message>
    <message>
        <source>Add %1 to %2 with validity %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is already in %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Remove %n prop(s) from %1</source>
        <translation>
            <numerusform>Remove %n prop from %1</numerusform>
            <numerusform>Remove %n props from %1</numerusform>
        </translation>
    </message>
    <message>
        <source>What the situation is (up to 255 characters)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::GroupPropsModel</name>
    <message>
        <source>fact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>false</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>assumption</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Validity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Meaning</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::MainWindow</name>
    <message>
        <source>Navigator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read-only</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a model with File ▸ Open… or drop a .db file here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a model file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Close Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close the open model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reload</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read the model file again (after sema-cli changed it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quit Sema</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Clear Recent Files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;English Notation Keywords</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Print the notation with English keywords (Action:, Precondition:) instead of the paper&apos;s Russian ones</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About Sema</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Recent &amp;Files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Main Toolbar</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No Recent Files</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1 read-only.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot Open Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” could not be opened as a model.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sema models (*.db *.sqlite *.sqlite3 *.sema);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1[*] — Sema</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>About Sema</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;Sema %1&lt;/h3&gt;&lt;p&gt;An editor for the semantic model of the RB-2 service robot: its terms, predicates, facts, rules and plans.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;p&gt;The model, its database and its notation follow Davydov and Platonov, Keldysh Institute of Applied Mathematics, preprint 2017-7.&lt;/p&gt;&lt;p&gt;Built with Qt %1.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save as Sema Model…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;opened&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n error(s)</source>
        <translation>
            <numerusform>%n error</numerusform>
            <numerusform>%n errors</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s)</source>
        <translation>
            <numerusform>%n warning</numerusform>
            <numerusform>%n warnings</numerusform>
        </translation>
    </message>
    <message>
        <source>&amp;Check Whole Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run every consistency check again, in the background</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Settings…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename the element shown; every place that uses it follows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Delete Element</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Delete the selected element (Undo brings it back)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Find in Navigator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Forward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New &amp;Term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New &amp;Group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New &amp;Predicate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New &amp;Logic Rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New &amp;Action Rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New &amp;Event Rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New &amp;Script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New Tas&amp;k</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the new element in the paper&apos;s notation; Ctrl+Enter creates it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Problems</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tables</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Graph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Go</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot Undo or Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model file refused the change.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot Delete</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The element was not deleted.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1. Undo (%2) brings it back.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move %1 from %2 to %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot Classify</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 was not made a subclass of %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New-term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New-group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create term %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot Create</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The element was not created.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New Model…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Create an empty model file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Import Notation…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add the terms, facts, rules and plans of a text file to the model (undoable)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Robot Database…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the database the robot reads</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Text Notation…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Write the whole model in the paper&apos;s notation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save as Sema &amp;Model…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy a database in the paper&apos;s schema to a new Sema model you can edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Opened %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 already exists; a new model needs a new file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No model is open for editing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Imported %1: %2 terms, %3 facts, %4 rules.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n warning(s): %1</source>
        <translation>
            <numerusform>%n warning: %1</numerusform>
            <numerusform>%n warnings: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>No model is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote the robot database %1: %2 terms, %3 rules, %4 scripts.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 already exists; choose a new file.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>model.db</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot Create Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” exists and could not be moved to the trash.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The new model was not created.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Import Notation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notation text (*.txt *.sema.txt);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot Import</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing from “%1” was added to the model.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Text Notation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Notation text (*.txt)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The notation was not written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrote %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Robot Database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Robot database (*.db)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot database must be another file than the model.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The robot database was not written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save as Sema Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No Sema model was written.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Undo: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Redo: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Redo: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>The model has %n error(s) the robot would act on; not exported. The first: %1</source>
        <translation>
            <numerusform>The model has %n error the robot would act on; not exported: %1</numerusform>
            <numerusform>The model has %n errors the robot would act on; not exported. The first: %1</numerusform>
        </translation>
    </message>
    <message>
        <source>The model could not be checked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>… and %n more.</source>
        <translation>
            <numerusform>… and %n more.</numerusform>
            <numerusform>… and %n more.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>The model has %n error(s) the robot would act on.</source>
        <translation>
            <numerusform>The model has %n error the robot would act on.</numerusform>
            <numerusform>The model has %n errors the robot would act on.</numerusform>
        </translation>
    </message>
    <message>
        <source>Fix them first, or export anyway.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show Problems</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Anyway</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Plan Debugger…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan for a goal, see why the robot plans what it plans, and explore states</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n task(s) failing</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Waiting: %1 is being written by another program…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Another program changed the model; the views show it as it is now. Text you had not applied is kept.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open from &amp;Server…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a model a team shares on a PostgreSQL server</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open from Server</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model&apos;s connection, as postgresql://USER@HOST:PORT/DATABASE?model=NAME.
The password comes from your ~/.pgpass file; do not type it here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is not a server connection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A connection starts with postgresql://; open a model file with Open…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The connection is not valid.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Password</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The server refused the password. Password for %1:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The server asks for a password. Password for %1:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change History</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot Revert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change #%1 was not reverted.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::MonteCarloChart</name>
    <message>
        <source>Success rate %1% (%2 of %3 runs)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Monte Carlo: run the plan from many seeds to see how often it reaches the goal, and which facts make it fail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>replan limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean steps %1, mean replans %2; seeds %3–%4; %5 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(cancelled after %1 of %2 runs)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No fact was ever found false.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Facts that most often caused a failure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 failure(s) in %2 run(s), %3 not reached; validity %4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>false</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>… and %1 more (Copy Report has them all)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::Navigator</name>
    <message>
        <source>Property</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Classification</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Part of</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Logic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Event</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter terms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter predicates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter groups</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter rules</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter scripts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter tasks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Terms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Groups</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rules</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scripts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No term matches “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n term(s) match.</source>
        <translation>
            <numerusform>%n term matches.</numerusform>
            <numerusform>%n terms match.</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n terms match; the tree shows %1 of them. Type more to narrow it.</source>
        <translation>
            <numerusform>%n term matches; the tree shows %1 of them. Type more to narrow it.</numerusform>
            <numerusform>%n terms match; the tree shows %1 of them. Type more to narrow it.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sema::ui::NotationPane</name>
    <message>
        <source>&amp;Apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Re&amp;vert</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply the text to the model as one undoable edit (Ctrl+Enter)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the element as it is in the model again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply Text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (in %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>also a subclass of %1: edit those in the group or the form</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A new element: edit the text, then Ctrl+Enter creates it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The element was changed elsewhere; your text is kept. Revert to see the model&apos;s version.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ctrl+Enter applies the text.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Applied: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1 has %n fact(s): too many to show as text. Edit them in the table above; File ▸ Export ▸ Text Notation writes them all.</source>
        <translation>
            <numerusform>%1 has %n fact: too many to show as text. Edit them in the table above; File ▸ Export ▸ Text Notation writes them all.</numerusform>
            <numerusform>%1 has %n facts: too many to show as text. Edit them in the table above; File ▸ Export ▸ Text Notation writes them all.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sema::ui::PlanDebugger</name>
    <message>
        <source>Add a goal first: the facts the plan must make true.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning… (Esc cancels)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Grounding the rules…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning: level %1 of the planning graph… (Esc cancels)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a task, or a context and a goal, then Plan (F5).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a model to plan in it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The Why Not? tab says why.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(the model changed since: Plan again to update)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No planning graph was built: a goal can never hold.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n level(s) built</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>levels off at %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ground: %1 facts, %2 actions; only what leads to the goal is drawn</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The graph could not be drawn: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>planning-graph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no plan to save: plan first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A script named “%1” exists already: choose another name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The plan&apos;s text has no name to replace.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved the plan as script %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No model is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A task needs a goal: add the facts the plan must make true.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Task</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A task named “%1” exists already: choose another name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved the goal and context as task %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan Debugger</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal and Context</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan Graph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Planning Graph</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Why Not?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State Explorer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show &amp;mutexes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Join the pairs of drawn facts (and actions) that cannot hold (or be done) together at a level</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan for the goal in the context (F5)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Stop planning (Esc)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save as &amp;Script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the plan as a Script of the model, one undoable edit (Ctrl+S)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save as &amp;Task</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the goal and the context as a Task, the model&apos;s regression test (Ctrl+Shift+S)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Copy Plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy the plan in the paper&apos;s notation (Ctrl+Shift+C)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export S&amp;VG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export P&amp;NG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Why Not? for %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open term %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::PlanSetup</name>
    <message>
        <source>(none: choose by hand)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Task:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Context: check the groups, drag them (or Alt+Up, Alt+Down) into order; later groups override earlier ones</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Goal:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the selected goal fact (Delete)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add Goal</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::PredicateForm</name>
    <message>
        <source>No slots yet: add the first one below.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add Slot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the predicate says (up to 255 characters)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a slot: type a type-term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Description:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Type:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Used by:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slots (each holds a type-term)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A prop&apos;s term in slot N must be the slot&apos;s type-term or a term below it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move this slot up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move this slot down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove this slot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown type %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Its props are classification edges: slot 1 is a subclass of slot 2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slot %1: a type-term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no props yet: any change is allowed</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n prop(s): a change must keep them fitting</source>
        <translation>
            <numerusform>%n prop: a change must keep it fitting</numerusform>
            <numerusform>%n props: a change must keep them fitting</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sema::ui::ProblemsModel</name>
    <message>
        <source>%1, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fix: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Element: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Check: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Problem</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Element</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fix</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model</source>
        <comment>the whole model, as where a problem is</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rule</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Script</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Task</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>#%1 (missing)</source>
        <comment>a prop or fact the model does not have: its ID</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Prop %1</source>
        <comment>a prop and its text: Prop ЭТО(Шкаф, Мебель)</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 #%2</source>
        <comment>an element without a name: its kind and ID, Group #12</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 «%2»</source>
        <comment>an element: its kind and name, Term «Шкаф»</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>name</source>
        <comment>the part of an element a problem is in</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>description</source>
        <comment>the part of an element a problem is in</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>type</source>
        <comment>the part of a predicate or rule a problem is in</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>number of slots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>number of parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>number of steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>superclasses</source>
        <comment>the part of a term a problem is in</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slot %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>prop %1</source>
        <comment>a prop in a group: prop ЭТО(Шкаф, Мебель)</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>parameter %1 (%2)</source>
        <comment>a rule&apos;s parameter: its number and variable</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>parameter %1</source>
        <comment>a rule&apos;s parameter: its number</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>precondition %1</source>
        <comment>a rule&apos;s statement: its section and number</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>effect+ %1</source>
        <comment>a rule&apos;s statement: its section and number</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>effect− %1</source>
        <comment>a rule&apos;s statement: its section and number</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>threshold</source>
        <comment>the part of a rule a problem is in</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>probability</source>
        <comment>the part of a rule a problem is in</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step %1</source>
        <comment>a script&apos;s step: its number</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>precondition, fact %1</source>
        <comment>a fact of a script&apos;s precondition</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>step %1, fact %2</source>
        <comment>a fact checked after a script&apos;s step</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>context %1</source>
        <comment>the Nth group of a task&apos;s context</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>goal %1</source>
        <comment>a task&apos;s Nth goal</comment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>duplicate key</source>
        <comment>rows of a table with the same key</comment>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::ProblemsWidget</name>
    <message>
        <source>The check was cancelled.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model could not be checked: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Errors (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Warnings (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show errors</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show warnings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All elements</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Terms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Props</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Groups</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rules</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scripts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter problems</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Checking… %p%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::RangeSpinBox</name>
    <message>
        <source>%1 is out of range: type a number from %2 to %3. It stays %4.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::RuleForm</name>
    <message>
        <source>Add a parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the selected parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the parameter up (plan steps give terms in this order)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the parameter down (plan steps give terms in this order)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the rule does (up to 255 characters)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Logic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Event</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Derives facts from facts (Логика)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the robot can do: a plan step (Действие)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What happens in the world, with a probability (Событие)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>default (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The least validity a precondition&apos;s facts need (0..100)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How likely the event is to happen (0..100)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Type:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Description:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Probability:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>T&amp;hreshold:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Precondition</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Effect+</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Effect−</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>only Event rules use one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>for Event rules</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>needed to simulate the event</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename rule %1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Describe rule %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make rule %1 of type %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set the threshold of rule %1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reset the threshold of rule %1 to the default (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set the probability of rule %1 to %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the probability of rule %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add parameter %1 to rule %2 and use it in %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a statement to %1 of rule %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove a statement from %1 of rule %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move a statement in %1 of rule %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Change a statement in %1 of rule %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Variable</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type or constant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Uses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>VarNo: the order plan steps give terms in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fixed constant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The variable, such as ?x; empty for a fixed constant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a constant term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The fixed constant this parameter always is</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a type</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The type of %1: it binds to this term or any below it; statements use %1 with this type</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unused</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Used by %n statement(s)</source>
        <translation>
            <numerusform>Used by %n statement</numerusform>
            <numerusform>Used by %n statements</numerusform>
        </translation>
    </message>
    <message>
        <source>Add parameter %1 to rule %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1 is used by %n statement(s): change them before removing the parameter.</source>
        <translation>
            <numerusform>%1 is used by %n statement: change it before removing the parameter.</numerusform>
            <numerusform>%1 is used by %n statements: change them before removing the parameter.</numerusform>
        </translation>
    </message>
    <message>
        <source>Remove parameter %1 of rule %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move parameter %1 of rule %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1 is used by %n statement(s): change them before making the parameter a fixed constant.</source>
        <translation>
            <numerusform>%1 is used by %n statement: change it before making the parameter a fixed constant.</numerusform>
            <numerusform>%1 is used by %n statements: change them before making the parameter a fixed constant.</numerusform>
        </translation>
    </message>
    <message>
        <source>Make parameter %1 of rule %2 the fixed constant %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is not a variable name: ? and a name without blanks, parentheses, commas or colons.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make parameter %1 of rule %2 the variable %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rename variable %1 of rule %2 to %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make the fixed constant of rule %1 %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Make %1 of rule %2 a %3</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::ScriptForm</name>
    <message>
        <source>Add Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the plan achieves (up to 255 characters)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No precondition: the plan may start anywhere.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a step: an Action rule or a plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Description:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Precondition (step 0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A new step binds each parameter to its type: choose the terms it acts on.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the new step&apos;s Action rule or plan.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no Action rule or plan “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::ScriptStepWidget</name>
    <message>
        <source>Open this rule or plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move this step up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move this step down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove this step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A sub-plan: it runs its own steps here.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Checked after the step:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>An Action rule or a plan: type its name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the step does: an Action rule applied to terms, or a sub-plan</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing is checked after this step.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action %1(%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Plan %1, %n step(s)</source>
        <translation>
            <numerusform>Plan %1, %n step</numerusform>
            <numerusform>Plan %1, %n steps</numerusform>
        </translation>
    </message>
    <message>
        <source>There is no Action rule or plan “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(a rule or plan that no longer exists)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fixed constant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A fixed constant parameter of the rule: always %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: %2 or a term below it</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Written to RecUser of every row you change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The system&apos;s language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Your name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A new language is used from the next start of Sema.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::SimTimeline</name>
    <message>
        <source>Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run a simulation to see it along time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Plan %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::SimulationView</name>
    <message>
        <source>There is no run to export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Could not write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Trace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>JSON files (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a goal to simulate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulating…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run simulates the plan from the seed; then step through it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Seed %1 · %2 (%3 of %4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulate the whole run from the seed, then show it from its start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the next moment of the run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Continue</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Go on to the next event, reflex, fault, failure, replan or the end</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run to End</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the whole run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back to the start of the run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Trace…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the run&apos;s trace as JSON</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy Trace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy the run&apos;s trace as text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Seed:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The seed decides which assumptions hold and which events fire: the same seed gives the same run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max &amp;replans:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How often the Monitor may replan before it gives up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scripts &amp;first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Look for a Script of the model whose steps reach the goal before asking the planner</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter facts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only changes and doubts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show only the facts changed at this moment and those the Monitor is unsure or wrong about</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Monte Carlo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>R&amp;uns:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many runs, with the seeds from the seed on</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run Monte Carlo</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulate the plan from many seeds: how often it reaches the goal, and which facts make it fail</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Simulating… %p%</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy Report</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Copy the Monte Carlo&apos;s report as text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The simulation could not run: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The Monte Carlo could not run: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::StateExplorer</name>
    <message>
        <source>Logic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Event</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a model and choose a context to explore its states.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>derived</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>made false</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no change</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>probability %1%</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%n fact(s) hold, %1 of them derived; %2 binding(s) apply.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Hidden: %1 fact(s) (the map, or the filter), %2 binding(s) that change nothing.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>After %n step(s) applied by hand: what they changed is highlighted.</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Fact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Validity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Binding</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Note</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Applicable bindings (double-click or Enter applies one)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Applied so far</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply the selected binding: step the state forward</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Back</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Undo the last binding applied here (Alt+Backspace)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Next Plan Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Apply the plan&apos;s next step (F11)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start again from the context&apos;s state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter facts and bindings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show the &amp;map</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Also show the certain facts that nothing changes (walls, doors&apos; places, classification)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State (double-click a fact to open it)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Show bindings that change no&amp;thing</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::StatementList</name>
    <message>
        <source>Remove the selected statement (Del)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the statement up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Move the statement down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Predicate:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>?x or constant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A variable of a type that fits the slot, or “constant” for a fixed term; type a new ?name to add a parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No statements. Add one with +.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select a statement to edit it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>any term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1. %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Slot %1 of %2: %3 or a term below it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameter %1 %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 %2 is not a parameter</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>constant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>type of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a term: %1 or below</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is a parameter: change its type in Parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A term that fits the slot: %1 or a term below it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model has no predicates yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Type the name of a predicate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no predicate “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” is not a variable name: ? and a name without blanks, parentheses, commas or colons.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a variable such as ?x, or “constant” and a term.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a statement after the selected one: choose its predicate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicate: type its name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The new statement&apos;s predicate: Enter adds the statement, Esc gives up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New statement:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::SummaryView</name>
    <message>
        <source>Open Model…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No model open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sema shows the semantic model of the RB-2 service robot.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a model file (File ▸ Open…, Ctrl+O), pick one from File ▸ Recent Files, or drop a .db file onto this window.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Terms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 type-terms, %2 constant-terms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Classification pairs</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>TermTypes: ancestor and descendant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Predicates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Props</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 slot rows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Groups</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 props with a validity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Rules</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 logic, %2 action, %3 event</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scripts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tasks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Deleted terms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>kept for the history</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Schema: %1. Read-only: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Schema: %1. Every edit is saved to the file as you make it; Undo takes it back.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Select an element in the navigator to edit it, or create one with Edit ▸ New.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Schema: %1, on a server the team shares. Every edit is saved there as you make it, and others&apos; edits appear here as they make them; Undo takes yours back.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::SvgGraphView</name>
    <message>
        <source>Could not write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom In</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom Out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The graph&apos;s SVG could not be read</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no graph to export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not enough memory for a %1×%2 image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Graph as PNG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Graph as SVG</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PNG images (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SVG images (*.svg)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export Graph</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::TableInspector</name>
    <message>
        <source>NULL</source>
        <comment>an SQL NULL in a table cell</comment>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>BLOB, %n byte(s)</source>
        <translation>
            <numerusform>BLOB, %n byte</numerusform>
            <numerusform>BLOB, %n bytes</numerusform>
        </translation>
    </message>
    <message>
        <source>NULL: no value (unlike an empty text)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Table:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>C&amp;olumn:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The tables of the file with their row counts: the robot&apos;s tables first, then any others</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter: contains, any case; =value for an exact match</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Shows the rows whose chosen column (or any column) contains the text, ignoring case. Start with = to match a whole value, e.g. =12 for an ID. NULL has no text and never matches. (Ctrl+F)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Refresh</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Read the tables again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All columns</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot read %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No model is open.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The file has no tables.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%Ln row(s)</source>
        <translation>
            <numerusform>%Ln row</numerusform>
            <numerusform>%Ln rows</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%Ln row(s) of %1</source>
        <translation>
            <numerusform>%Ln row of %1</numerusform>
            <numerusform>%Ln rows of %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sema::ui::TaskForm</name>
    <message>
        <source>Add</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Up</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Down</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The plan may have at most this many steps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The plan&apos;s validity (the least validity it relies on) must be at least this</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>At least this percentage of simulated runs must reach the goal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>How many runs the simulation makes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What the task checks (up to 255 characters)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a group: type its name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No goal yet: add the facts the plan must make true.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add Goal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a plan is found</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no plan exists</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Description:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Context (later groups override earlier ones)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Goal (facts the plan must make true)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Expected outcome</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Expect:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Max &amp;steps:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Min &amp;validity:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Min su&amp;ccess:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Runs:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“none”: the task sets no limit there.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose the group to add to the context.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no group “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is already in the context.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is already a goal.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::TasksWidget</name>
    <message>
        <source>running %1 of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>not run yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The tasks could not be run: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The model has no tasks.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not run yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>out of date: Run Tasks (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Run Tasks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run Tasks</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run the model&apos;s tasks again, in the background (%1)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run every task of the model again, in the background</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Run automatically after every edit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Task</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Result</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::TermForm</name>
    <message>
        <source>What the term means (up to 255 characters)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a superclass…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add a subclass…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Add the term typed on the left (Enter)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Remove the selected terms (Del)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Description:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Superclasses (это)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Subclasses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where it is used (its volume)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In no group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>In %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>… and %n more</source>
        <translation>
            <numerusform>… and %n more</numerusform>
            <numerusform>… and %n more</numerusform>
        </translation>
    </message>
    <message>
        <source>No prop names this term.</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Remove %n superclass(es) of %1</source>
        <translation>
            <numerusform>Remove %n superclass of %1</numerusform>
            <numerusform>Remove %n superclasses of %1</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Remove %n subclass(es) of %1</source>
        <translation>
            <numerusform>Remove %n subclass of %1</numerusform>
            <numerusform>Remove %n subclasses of %1</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>sema::ui::TermPicker</name>
    <message>
        <source>Type the name of a term.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no term “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” does not fit here: it is not %2 or below it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>“%1” cannot be chosen here.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::TermTreeModel</name>
    <message>
        <source>type-term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>constant-term</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Term</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::WhyNotView</name>
    <message>
        <source>any %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (constant):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no rule “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no term “%1”.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 applies here in %2 of %3 binding(s).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 applies in none of its %3 binding(s) here.%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Threshold %1. The most promising bindings first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only the first %1 bindings were judged.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: applies, validity %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>%1: %n failure(s)</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Add a goal in the panel on the left first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Every goal fact can be reached in this context.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Some goal facts can never hold in this context:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Rule:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The rule you expected to apply</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Why Not?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Judge each binding&apos;s preconditions in the context&apos;s state</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Why No &amp;Plan?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Which goal facts can never hold in the context, and the earliest level of the others</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pin parameters to the terms you expected (leave a field empty for any term of its type). Double-click a line to open its rule or fact.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::sim::StateModel</name>
    <message>
        <source>true</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>false</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>derived</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Became true at this moment.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Became false at this moment.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A derived fact: the Monitor derives it from what it believes when it plans.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The Monitor believes it false, but it holds in the world.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The Monitor is sure of it, but it does not hold in the world.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The Monitor is not sure of it (validity %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Whether the fact holds in the simulated world</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The validity the Monitor believes the fact at</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Fact</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>World</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Monitor</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>sema::ui::sim::TraceModel</name>
    <message>
        <source>Where</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>What happens</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
