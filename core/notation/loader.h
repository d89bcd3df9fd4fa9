#pragma once

#include "model/model.h"
#include "notation/ast.h"

namespace sema::notation {

struct LoadReport
{
    int terms = 0, predicates = 0, groups = 0, props = 0, memberships = 0, rules = 0, scripts = 0,
        tasks = 0;
    QStringList warnings;
    Edit edit; // the changes, when journalled (an undoable import)
};

// Adds what a parsed file defines to the model, in one transaction: all or
// nothing. Names may be used before they are defined; what already exists
// with the same definition is left alone; a different definition is an error
// that names both places.
Result<LoadReport> load(Model &model, const Document &doc, bool journal = false);

// Reads a UTF-8 file, parses and loads it.
Result<LoadReport> loadFile(Model &model, const QString &path, bool journal = false);
// A notation file's text; an error for a file that cannot be read or is not UTF-8.
Result<QString> readTextFile(const QString &path);

} // namespace sema::notation
