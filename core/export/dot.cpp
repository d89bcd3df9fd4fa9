#include "export/dot.h"

namespace sema {

namespace {

QByteArray quoted(const QString &text, bool label)
{
    QString out;
    out.reserve(text.size() + 2);
    out += QLatin1Char('"');
    for (QChar c : text) {
        if (c == QLatin1Char('"') || c == QLatin1Char('\\'))
            out += QLatin1Char('\\') + c;
        else if (c == QLatin1Char('\n'))
            out += QLatin1String("\\n");
        else if (c == QLatin1Char('\r'))
            continue; // a CRLF line break is one break
        else if (c.unicode() < 0x20)
            out += QLatin1Char(' ');
        else if (label && c == QLatin1Char('&'))
            out += QLatin1String("&amp;");
        else
            out += c;
    }
    out += QLatin1Char('"');
    return out.toUtf8();
}

} // namespace

QByteArray dotString(const QString &text)
{
    return quoted(text, false);
}

QByteArray dotLabel(const QString &text)
{
    return quoted(text, true);
}

QByteArray dotHtml(const QString &text)
{
    QString out;
    out.reserve(text.size());
    for (QChar c : text) {
        if (c == QLatin1Char('&'))
            out += QLatin1String("&amp;");
        else if (c == QLatin1Char('<'))
            out += QLatin1String("&lt;");
        else if (c == QLatin1Char('>'))
            out += QLatin1String("&gt;");
        else if (c == QLatin1Char('"'))
            out += QLatin1String("&quot;");
        else if (c == QLatin1Char('\n'))
            out += QLatin1String("<BR/>");
        else if (c == QLatin1Char('\r'))
            continue;
        else if (c.unicode() < 0x20)
            out += QLatin1Char(' ');
        else
            out += c;
    }
    return out.toUtf8();
}

} // namespace sema
