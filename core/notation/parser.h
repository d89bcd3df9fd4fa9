#pragma once

#include "notation/ast.h"
#include "util/result.h"

namespace sema::notation {

// Parses a whole notation file. On the first error, returns
// "file:line:column: found …, expected …" and nothing else; with an empty
// fileName, "line:column: …" (the warnings likewise).
Result<Document> parse(const QString &text, const QString &fileName);

// One fact, as on the command line: `РБ-НАХОДИТСЯ-НА_(Позиция-Кухня)`.
// The error names the column of the offending character.
Result<FactAst> parseFact(const QString &text);

} // namespace sema::notation
