#pragma once

// Editing one element through its text: the editor's text pane shows an
// element as Printer prints it (Printer::term, predicate, group, rule, script,
// task), the user edits it and applies it as one undoable edit.

#include "model/model.h"
#include "notation/ast.h"

#include <optional>

namespace sema::notation {

enum class ElementType { Term, Predicate, Group, Rule, Script, Task };

// Applies text that defines exactly one element of the type, in the notation
// (Russian or English keywords), as one Model::edit: one transaction, one undo
// step. With id 0 it creates the element; otherwise it replaces element id,
// which keeps its ID (a new name renames it, and every use follows):
// - term: name, description (none = empty), and the superclasses no group
//   holds become the listed ones (Model::addSuperclass, removeSuperclass);
//   an edge a group holds is the group's, and listing it changes nothing;
// - predicate: Model::updatePredicate;
// - group: name, description, and its memberships become exactly the listed
//   facts with their validities (100 when none); a fact that names no prop yet
//   creates it (Model::createProp);
// - rule, script, task: Model::updateRule, updateScript, updateTask; facts of
//   scripts and tasks create their props as needed.
// Names must name live elements of the model, except the element's own (new)
// name, which a term's superclass or a script's sub-plan may use. Text that
// says what the element already is gives an Edit with no changes (id set), and
// nothing is written. The Edit's description reads "Change rule Name" (or the
// one edit it made, "Rename term A to B"), "Create term Name" for id 0.
//
// Errors are "line:column: message" (the text has no file name), placed at
// the name or fact they concern: the parser's ("found …, expected …"), the
// loader's ("unknown term 'Шкафф' (expected a term defined in the model or in
// this file)"), and the model's validation (checkRule, checkScript,
// checkPropTerms …) at the element's name. A failed apply changes nothing.
Result<Edit> applyDefinition(Model &m, ElementType type, Id id, const QString &text);

// What applyDefinition would say about the text, without writing anything or
// starting a transaction: cheap enough to run as the user types. It checks
// what the model checks before writing; refusals only the write itself finds
// (a removed superclass edge that a script still uses, a cycle made by two new
// edges of one group, props that no longer fit a changed predicate) come from
// applyDefinition alone.
Status checkDefinition(const Model &m, ElementType type, Id id, const QString &text);

// One fact as the command line and the plan panel take it
// (`РБ-НАХОДИТСЯ-НА_(Позиция-Кухня)`, or `A это B`): the predicate and terms
// it names in the model, which need not be a prop. Errors are "column N:
// message", at the offending character or name.
Result<std::pair<Id, QList<Id>>> resolveFact(const Model &m, const QString &text);
// The same for a fact already parsed (a plan's, a task's); errors are
// "line:column: message" at the fact's place in its text.
Result<std::pair<Id, QList<Id>>> resolveFact(const Model &m, const FactAst &fact);

// The place an error names, for the editor's underline; 1-based.
struct TextPosition
{
    int line = 0, column = 0;
    QString message; // the error without its place
};

// The place of an error in the form "file:line:column: message" or
// "line:column: message"; nullopt when it names none.
std::optional<TextPosition> errorPosition(const QString &error);

} // namespace sema::notation
