#pragma once

#include "model/types.h"
#include "util/result.h"

#include <QVariantMap>

namespace sema {

class Database;
class Writer;

// The rows of each element as stored (DESIGN §2), written in one place for
// every path that writes them: the model's edits, the text loader and the
// robot export. Only writing: validation is the caller's.
namespace rows {

// The element's own row, without its ID (for updates).
QVariantMap predicate(const Predicate &p);
QVariantMap rule(const Rule &r);
QVariantMap script(const Script &s);
QVariantMap task(const Task &t);

// The row and the rows that hang on it.
Status insertTerm(Writer &w, const Term &t);
Status insertProp(Writer &w, const Prop &p); // one row per slot
Status insertPredicate(Writer &w, const Predicate &p);
Status insertGroup(Writer &w, const Group &g);
Status insertRule(Writer &w, const Rule &r);
Status insertScript(Writer &w, const Script &s);
Status insertTask(Writer &w, const Task &t);
// Only the row of a script: the loader writes steps later, once every plan it
// names has an ID.
Status insertScriptRow(Writer &w, const Script &s);

// The dependent rows alone (after an update removed the old ones).
Status writePredicateSlots(Writer &w, const Predicate &p);
Status writeRuleBody(Writer &w, const Rule &r);
Status writeScriptBody(Writer &w, const Script &s);
Status writeTaskBody(Writer &w, const Task &t);

// Removes the dependent rows of an element (RuleID, ScriptID or TaskID = id)
// before its body is rewritten, journalled like any other write.
Status
removeChildren(Writer &w, const Database &db, const QString &table, const QString &owner, Id id);

} // namespace rows
} // namespace sema
