// One fact as the command line and the plan panel take it
// (`РБ-НАХОДИТСЯ-НА_(Позиция-Кухня)`), resolved against the sample apartment.
#include "fuzzing.h"
#include "model/model.h"
#include "notation/apply.h"
#include "store/database.h"

#include <cstddef>
#include <cstdint>

using namespace sema;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    fuzz::ensureApplication("fuzz_fact");
    static std::unique_ptr<Database> db = [] {
        Result<std::unique_ptr<Database>> d =
            Database::open(QStringLiteral(SEMA_SAMPLE_DB), Database::Mode::ReadOnly);
        return d ? std::move(d).value() : nullptr;
    }();
    if (!db)
        return 0;
    static Model model(*db);
    (void)notation::resolveFact(model, QString::fromUtf8(reinterpret_cast<const char *>(data),
                                                         static_cast<qsizetype>(size)));
    return 0;
}
