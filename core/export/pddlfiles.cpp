// Around the PDDL generator: identifiers for the model's names (Fast Downward
// reads ASCII outside comments and folds case) and writing the two files.
#include "export/pddl.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryFile>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace sema::pddl {

namespace {

// Russian and Ukrainian letters, lower case (a BGN-like, readable ASCII).
const char *cyrillic(char32_t c)
{
    // а … я in Unicode order.
    static const char *const table[32] = {
        "a", "b", "v", "g", "d", "e",  "zh", "z",  "i",  "y",    "k", "l", "m", "n", "o",  "p",
        "r", "s", "t", "u", "f", "kh", "ts", "ch", "sh", "shch", "",  "y", "",  "e", "yu", "ya",
    };
    if (c >= U'а' && c <= U'я')
        return table[c - U'а'];
    switch (c) {
    case U'ё':
        return "e";
    case U'є':
        return "ye";
    case U'і':
        return "i";
    case U'ї':
        return "yi";
    case U'ґ':
        return "g";
    default:
        return nullptr;
    }
}

const char *symbol(char32_t c)
{
    switch (c) {
    case U'<':
        return "lt";
    case U'>':
        return "gt";
    case U'=':
        return "eq";
    case U'+':
        return "plus";
    case U'*':
        return "star";
    case U'&':
        return "and";
    case U'%':
        return "pct";
    case U'№':
    case U'#':
        return "no";
    default:
        return nullptr;
    }
}

} // namespace

QString identifier(const QString &name, const QString &prefix)
{
    QString out;
    auto word = [&](const char *w) {
        // A spelled-out symbol stands apart from letters around it.
        if (!out.isEmpty() && out.back().isLetterOrNumber())
            out += QLatin1Char('_');
        out += QLatin1String(w);
    };
    const QList<uint> codes = name.toLower().toUcs4();
    for (int i = 0; i < codes.size(); ++i) {
        const char32_t c = codes[i];
        if ((c >= U'a' && c <= U'z') || (c >= U'0' && c <= U'9') || c == U'-' || c == U'_') {
            out += QChar(static_cast<char16_t>(c));
        } else if (const char *t = cyrillic(c)) {
            out += QLatin1String(t);
        } else if (const char *w = symbol(c)) {
            word(w);
            if (i + 1 < codes.size() && QChar::isLetterOrNumber(codes[i + 1]))
                out += QLatin1Char('_');
        } else if (c == U'?' || c == U'"' || c == U'\'') {
            // Variable marks and quotes carry no meaning in the name.
        } else if (c < 0x80 || QChar::isSpace(c)) {
            out += QLatin1Char('_');
        } else {
            // Other letters: their ASCII base letter when they have one (é -> e).
            const QString base = QString::fromUcs4(&c, 1).normalized(QString::NormalizationForm_KD);
            QString ascii;
            for (QChar b : base)
                if (b.unicode() < 0x80 && b.isLetterOrNumber())
                    ascii += b.toLower();
            out += ascii.isEmpty()
                       ? QStringLiteral("u%1").arg(static_cast<uint>(c), 4, 16, QLatin1Char('0'))
                       : ascii;
        }
    }
    // The paper's names often start or end with "_" (_НАХОДИТСЯ-В_): no meaning either.
    qsizetype from = 0, to = out.size();
    while (from < to && (out[from] == QLatin1Char('_') || out[from] == QLatin1Char('-')))
        ++from;
    while (to > from && (out[to - 1] == QLatin1Char('_') || out[to - 1] == QLatin1Char('-')))
        --to;
    out = out.mid(from, to - from);
    if (out.isEmpty())
        return prefix;
    if (!(out[0] >= QLatin1Char('a') && out[0] <= QLatin1Char('z')))
        out = prefix + QLatin1Char('-') + out;
    return out;
}

Status writePddl(const Export &e, const QString &dir)
{
    const QFileInfo info(dir);
    if (info.exists() && !info.isDir())
        return Error{QStringLiteral("%1: exists and is not a directory").arg(dir)};
    if (!QDir().mkpath(dir))
        return Error{QStringLiteral("%1: cannot create the directory").arg(dir)};
    const QDir d(dir);
    struct Part
    {
        QString target;
        const QString *text;
        std::unique_ptr<QTemporaryFile> temp;
    };
    Part parts[] = {{d.filePath(QStringLiteral("domain.pddl")), &e.domain, nullptr},
                    {d.filePath(QStringLiteral("problem.pddl")), &e.problem, nullptr}};
    // Both complete before either replaces an old file.
    for (Part &p : parts) {
        p.temp = std::make_unique<QTemporaryFile>(p.target + QStringLiteral(".XXXXXX"));
        if (!p.temp->open())
            return Error{
                QStringLiteral("%1: cannot write: %2").arg(p.target, p.temp->errorString())};
        const QByteArray bytes = p.text->toUtf8();
        if (p.temp->write(bytes) != bytes.size() || !p.temp->flush())
            return Error{
                QStringLiteral("%1: cannot write: %2").arg(p.target, p.temp->errorString())};
        p.temp->setPermissions(QFile::ReadOwner | QFile::WriteOwner | QFile::ReadGroup |
                               QFile::ReadOther);
        p.temp->close();
    }
    for (Part &p : parts) {
        // rename(2) replaces the target atomically; QFile::rename would refuse an existing file.
        if (std::rename(QFile::encodeName(p.temp->fileName()).constData(),
                        QFile::encodeName(p.target).constData()) != 0)
            return Error{QStringLiteral("%1: cannot write: %2")
                             .arg(p.target, QString::fromLocal8Bit(std::strerror(errno)))};
        p.temp->setAutoRemove(false);
    }
    return {};
}

} // namespace sema::pddl
