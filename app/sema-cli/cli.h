#pragma once

// What the sema-cli commands share: the exit codes of DESIGN §5 and the
// streams they write to.

#include "store/database.h"
#include "util/result.h"

#include <QCommandLineParser>
#include <QStringList>
#include <QTextStream>

#include <memory>

namespace sema::cli {

enum Exit { Ok = 0, InputErrors = 1, Usage = 2, NoPlan = 3, NotReached = 4 };

QTextStream &err();
QTextStream &out();
// "sema-cli: message" on stderr; returns code.
int fail(int code, const QString &message);
QString userName();
Result<std::unique_ptr<Database>> openForReading(const QString &path);

int cmdPlan(const QStringList &args, const QCommandLineParser &p);
int cmdValidate(const QStringList &args, const QCommandLineParser &p);

} // namespace sema::cli
