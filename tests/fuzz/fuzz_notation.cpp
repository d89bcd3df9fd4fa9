// The notation parser on arbitrary bytes, then the loader into an empty model
// when it parses: every input gets a result or one error, never a crash.
#include "fuzzing.h"
#include "notation/loader.h"
#include "notation/parser.h"
#include "store/database.h"

#include <QTemporaryDir>

#include <cstddef>
#include <cstdint>

using namespace sema;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    fuzz::ensureApplication("fuzz_notation");
    static QTemporaryDir dir;
    static std::unique_ptr<Database> db = [] {
        Result<std::unique_ptr<Database>> d =
            Database::create(dir.filePath(QStringLiteral("fuzz.db")), QStringLiteral("fuzz"));
        return d ? std::move(d).value() : nullptr;
    }();
    if (!db)
        return 0;
    const QString text =
        QString::fromUtf8(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    Result<notation::Document> doc = notation::parse(text, QStringLiteral("fuzz.txt"));
    if (!doc)
        return 0;
    Model model(*db, QStringLiteral("fuzz"));
    // All or nothing: a load that succeeds is undone, so every input starts empty.
    Result<notation::LoadReport> loaded = notation::load(model, *doc, true);
    if (loaded && !loaded->edit.changes.isEmpty())
        (void)model.undo(loaded->edit);
    return 0;
}
