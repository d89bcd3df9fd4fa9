#pragma once

#include "notation/ast.h"

#include <QList>
#include <QString>

namespace sema::notation {

struct Token
{
    // Comment only with Lexer::KeepComments (for the editor's highlighting).
    enum Kind { Word, String, LParen, RParen, Comma, Colon, Comment, End } kind = End;
    QString text; // Word: the name; String: the unescaped text
    Pos pos;
    bool lineStart = false; // first token on its line
    qsizetype offset = 0;   // where it starts in the text, in UTF-16 units
    qsizetype length = 0;   // how many UTF-16 units it spans (quotes included)
};

// Splits notation text into tokens. Names are runs of anything but white
// space, parentheses, commas and colons; "…" is a quoted string; # starts a
// comment at the beginning of a token.
class Lexer final
{
public:
    enum Mode { DropComments, KeepComments };
    explicit Lexer(const QString &text, Mode mode = DropComments);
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
    Mode m_mode;
    QString m_error;
    Pos m_errorPos;
};

} // namespace sema::notation
