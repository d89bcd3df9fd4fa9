// A model file of arbitrary bytes: opened read-only and read as every command
// reads a model (each kind of element, the full check). A refusal is fine; a
// crash, a hang or a sanitizer report is not.
#include "check/checker.h"
#include "fuzzing.h"
#include "model/model.h"
#include "store/database.h"

#include <QFile>
#include <QTemporaryDir>

#include <cstddef>
#include <cstdint>

using namespace sema;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    fuzz::ensureApplication("fuzz_open");
    static QTemporaryDir dir;
    static int n = 0;
    const QString path = dir.filePath(QStringLiteral("in-%1.db").arg(++n));
    {
        QFile f(path);
        if (!f.open(QIODevice::WriteOnly))
            return 0;
        f.write(reinterpret_cast<const char *>(data), static_cast<qint64>(size));
    }
    {
        Result<std::unique_ptr<Database>> db = Database::open(path, Database::Mode::ReadOnly);
        if (db) {
            const Model model(*db.value());
            model.terms();
            model.props();
            model.groups();
            model.memberships();
            model.rules();
            model.scripts();
            model.tasks();
            (void)check::Checker::run(*db.value());
        }
    }
    for (const char *suffix : {"", "-wal", "-shm"})
        QFile::remove(path + QLatin1String(suffix));
    return 0;
}
