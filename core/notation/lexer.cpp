#include "lexer.h"

#include "notation/keywords.h"

namespace sema::notation {

Lexer::Lexer(const QString &text, Mode mode)
    : m_text(text)
    , m_mode(mode)
{}

bool Lexer::isNameChar(QChar c)
{
    return !c.isSpace() && c != QLatin1Char('(') && c != QLatin1Char(')') &&
           c != QLatin1Char(',') && c != QLatin1Char(':');
}

QList<Token> Lexer::tokens()
{
    QList<Token> out;
    out.reserve(m_text.size() / 6 + 16); // about one token per six characters in real models
    int line = 1, col = 1;
    bool lineStart = true;
    const qsizetype n = m_text.size();
    qsizetype i = 0;
    if (n > 0 && m_text[0] == QChar(0xFEFF)) // byte-order mark
        i = 1;
    auto advance = [&](qsizetype count) {
        for (qsizetype k = 0; k < count && i < n; ++k, ++i) {
            const bool lineBreak = m_text[i] == QLatin1Char('\n') ||
                                   (m_text[i] == QLatin1Char('\r') &&
                                    (i + 1 >= n || m_text[i + 1] != QLatin1Char('\n')));
            if (lineBreak) {
                ++line;
                col = 1;
                lineStart = true;
            } else if (!m_text[i].isLowSurrogate()) {
                ++col;
            }
        }
    };
    while (i < n) {
        const QChar c = m_text[i];
        if (c.isSpace()) {
            advance(1);
            continue;
        }
        Token t;
        t.pos = {line, col};
        t.offset = i;
        t.lineStart = lineStart;
        lineStart = false;
        if (c == QLatin1Char('#')) {
            while (i < n && m_text[i] != QLatin1Char('\n') && m_text[i] != QLatin1Char('\r'))
                advance(1);
            if (m_mode == KeepComments) {
                t.kind = Token::Comment;
                t.length = i - t.offset;
                t.text = m_text.mid(t.offset, t.length);
                out << std::move(t);
            }
            lineStart = true;
            continue;
        }
        if (c == QLatin1Char('(') || c == QLatin1Char(')') || c == QLatin1Char(',') ||
            c == QLatin1Char(':')) {
            t.kind = c == QLatin1Char('(')   ? Token::LParen
                     : c == QLatin1Char(')') ? Token::RParen
                     : c == QLatin1Char(',') ? Token::Comma
                                             : Token::Colon;
            t.text = c;
            t.length = 1;
            advance(1);
            out << std::move(t);
            continue;
        }
        if (c == QLatin1Char('"')) {
            t.kind = Token::String;
            advance(1);
            QString s;
            bool closed = false;
            while (i < n) {
                const QChar d = m_text[i];
                if (d == QLatin1Char('"')) {
                    advance(1);
                    closed = true;
                    break;
                }
                if (d == QLatin1Char('\\') && i + 1 < n) {
                    const QChar e = m_text[i + 1];
                    s += e == QLatin1Char('n')   ? QChar(QLatin1Char('\n'))
                         : e == QLatin1Char('t') ? QChar(QLatin1Char('\t'))
                                                 : e;
                    advance(2);
                    continue;
                }
                s += d;
                advance(1);
            }
            if (!closed) {
                m_error = QStringLiteral("unterminated string (expected a closing \")");
                m_errorPos = t.pos;
                out << Token{Token::End, {}, {line, col}, false, i, 0};
                return out;
            }
            t.text = s;
            t.length = i - t.offset;
            out << t;
            continue;
        }
        t.kind = Token::Word;
        const qsizetype start = i;
        while (i < n && isNameChar(m_text[i]))
            advance(1);
        t.text = m_text.mid(start, i - start);
        t.length = i - start;
        out << t;
    }
    out << Token{Token::End, {}, {line, col}, lineStart, n, 0};
    return out;
}

QString Lexer::quoted(const QString &text)
{
    QString s = QStringLiteral("\"");
    for (QChar c : text) {
        if (c == QLatin1Char('"') || c == QLatin1Char('\\'))
            s += QLatin1Char('\\');
        if (c == QLatin1Char('\n'))
            s += QStringLiteral("\\n");
        else if (c == QLatin1Char('\t'))
            s += QStringLiteral("\\t");
        else
            s += c;
    }
    return s + QLatin1Char('"');
}

QString Lexer::quoteIfNeeded(const QString &name)
{
    bool plain = !name.isEmpty() && name[0] != QLatin1Char('"') && name[0] != QLatin1Char('#') &&
                 name[0] != QLatin1Char('?') && !isReservedWord(name) && name != QLatin1String("*");
    for (QChar c : name)
        plain = plain && isNameChar(c);
    return plain ? name : quoted(name);
}

} // namespace sema::notation
