#pragma once

#include "model/types.h"

#include <QStringList>

namespace sema {

class Database;

// What still names an element, for the refusals of edits that would take it
// out of the model (a delete, a revert).

// Live predicates, rules and scripts naming a term, other than in props.
QStringList termUses(const Database &db, Id id);
// Props (live, or deleted) that name the term in any slot.
QList<Id> propsNamingTerm(const Database &db, Id term, bool deleted);
// Live scripts and tasks naming a prop as a fact.
QStringList propUses(const Database &db, Id propId);
// The first three uses, and how many more.
QString usesText(const QStringList &uses);

} // namespace sema
