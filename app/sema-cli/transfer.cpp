// sema-cli push and pull: a model between a file and a team server.
#include "store/transfer.h"

#include "cli.h"

using namespace sema;

namespace sema::cli {

namespace {

int copy(const QString &command,
         const QString &from,
         const QString &to,
         bool toServer,
         const QCommandLineParser &p)
{
    if (isServerLocation(to) != toServer || isServerLocation(from) == toServer)
        return fail(Usage,
                    toServer ? QStringLiteral("push copies a model file to a server: sema-cli push "
                                              "MODEL.db postgresql://…?model=NAME")
                             : QStringLiteral("pull copies a model from a server to a file: "
                                              "sema-cli pull postgresql://…?model=NAME MODEL.db"));
    auto db = openForReading(from);
    if (!db)
        return fail(Usage, db.error());
    Result<CopyReport> report =
        copyModel(*db.value(), to, userName(), p.isSet(QStringLiteral("force")));
    if (!report)
        return fail(Usage, report.error());
    out() << to << ": " << command << "ed " << report->rows << " rows of " << report->tables
          << " tables from " << from << Qt::endl;
    return Ok;
}

} // namespace

int cmdPush(const QStringList &args, const QCommandLineParser &p)
{
    if (args.size() != 2)
        return fail(Usage, QStringLiteral("push takes two arguments: MODEL.db CONNECTION"));
    return copy(QStringLiteral("push"), args[0], args[1], true, p);
}

int cmdPull(const QStringList &args, const QCommandLineParser &p)
{
    if (args.size() != 2)
        return fail(Usage, QStringLiteral("pull takes two arguments: CONNECTION MODEL.db"));
    return copy(QStringLiteral("pull"), args[0], args[1], false, p);
}

} // namespace sema::cli
