#pragma once

#include <QString>

namespace sema {

// UTF-8 literal to QString: SQL and names in the core are written as UTF-8
// source text (QT_NO_CAST_FROM_ASCII forbids the implicit conversion).
inline QString L(const char *utf8)
{
    return QString::fromUtf8(utf8);
}

} // namespace sema
