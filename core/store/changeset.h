#pragma once

#include <QList>
#include <QVariantList>

namespace sema {

namespace schema {
struct Table;
}

// One row before and after an edit: before empty = the row was inserted,
// after empty = the row was deleted. Whole rows, audit columns included, so
// reverting restores the file exactly.
struct RowChange
{
    const schema::Table *table = nullptr;
    QVariantList before;
    QVariantList after;
};

// What one edit did to the database, in order; enough to revert and redo it.
struct ChangeSet
{
    QList<RowChange> rows;
    bool isEmpty() const { return rows.isEmpty(); }
};

} // namespace sema
