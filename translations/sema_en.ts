<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US" sourcelanguage="en_US">
<context>
    <name>Document</name>
    <message>
        <source>Sema model</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the paper&apos;s robot schema (from another tool, or an older Sema)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ElementText</name>
    <message numerus="yes">
        <source>and %n more</source>
        <translation>
            <numerusform>and %n more</numerusform>
            <numerusform>and %n more</numerusform>
        </translation>
    </message>
    <message>
        <source>in no group</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(this element is no longer in the model)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Superclasses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Subclasses</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>All types it fits (TermTypes)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Props it takes part in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Props</source>
        <translation type="unfinished"></translation>
    </message>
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
        <source>the description of term &apos;%1&apos; has %2 characters (at most %3)</source>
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
        <source>This version of Sema shows a model without changing it; editing comes in a later version.</source>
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
        <source>&amp;Navigator</source>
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
        <source>Schema: %1. Opened read-only: this version of Sema shows a model; editing comes later.</source>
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
        <source>Select an element in the navigator to see it in the paper&apos;s notation.</source>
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
</TS>
