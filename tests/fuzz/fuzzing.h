#pragma once

#include <QCoreApplication>

namespace sema::fuzz {

// QtSql needs an application object; a fuzz target has no main() of its own,
// so the first input makes one, and it lives to the end of the process.
inline void ensureApplication(const char *name)
{
    static int argc = 1;
    static char *argv[] = {const_cast<char *>(name), nullptr};
    static QCoreApplication app(argc, argv);
}

} // namespace sema::fuzz
