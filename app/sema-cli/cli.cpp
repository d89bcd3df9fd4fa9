#include "cli.h"

namespace sema::cli {

QTextStream &err()
{
    static QTextStream s(stderr);
    return s;
}

QTextStream &out()
{
    static QTextStream s(stdout);
    return s;
}

int fail(int code, const QString &message)
{
    err() << "sema-cli: " << message << Qt::endl;
    return code;
}

QString userName()
{
    for (const char *var : {"SEMA_USER", "USER", "USERNAME"})
        if (qEnvironmentVariableIsSet(var) && !qEnvironmentVariable(var).isEmpty())
            return qEnvironmentVariable(var);
    return QStringLiteral("sema");
}

Result<std::unique_ptr<Database>> openForReading(const QString &path)
{
    return Database::open(path, Database::Mode::ReadOnly);
}

} // namespace sema::cli
