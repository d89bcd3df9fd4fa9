#pragma once

#include "notation/ast.h"

#include <QList>
#include <QString>

namespace sema::notation {

struct Token
{
    enum Kind { Word, String, LParen, RParen, Comma, Colon, End } kind = End;
    QString text; // Word: the name; String: the unescaped text
    Pos pos;
    bool lineStart = false; // first token on its line
};

// Splits notation text into tokens. Names are runs of anything but white
// space, parentheses, commas and colons; "…" is a quoted string; # starts a
// comment at the beginning of a token.
class Lexer final
{
public:
    explicit Lexer(const QString &text);
    // The tokens, ending with End; on an unterminated string, error is set.
    QList<Token> tokens();
    const QString &error() const { return m_error; }
    Pos errorPos() const { return m_errorPos; }

    static bool isNameChar(QChar c);
    // The name as the printer writes it: quoted when it would not read back as one name.
    static QString quoteIfNeeded(const QString &name);
    static QString quoted(const QString &text);

private:
    QString m_text;
    QString m_error;
    Pos m_errorPos;
};

} // namespace sema::notation
