#include "notationhighlighter.h"

#include "notation/keywords.h"
#include "notation/lexer.h"

#include <QTextDocument>

namespace sema::ui {

using notation::Lexer;
using notation::Token;

namespace {

QTextCharFormat charFormat(const QColor &colour, bool bold = false, bool italic = false)
{
    QTextCharFormat f;
    f.setForeground(colour);
    if (bold)
        f.setFontWeight(QFont::Bold);
    f.setFontItalic(italic);
    return f;
}

bool isNumber(const QString &word)
{
    bool ok = false;
    word.toInt(&ok);
    return ok;
}

} // namespace

NotationHighlighter::NotationHighlighter(QTextDocument *document)
    : QSyntaxHighlighter(document)
    // Mid-tone colours that read on a light and on a dark background.
    , m_keyword(charFormat(QColor(0x3b, 0x6e, 0xc4), true))
    , m_predicate(charFormat(QColor(0x0e, 0x8a, 0x7d)))
    , m_variable(charFormat(QColor(0xa8, 0x4e, 0xb8)))
    , m_number(charFormat(QColor(0xc2, 0x6b, 0x12)))
    , m_string(charFormat(QColor(0x6f, 0x8f, 0x1f)))
    , m_comment(charFormat(QColor(0x88, 0x88, 0x88), false, true))
    , m_control(charFormat(QColor(0xd0, 0x3b, 0x3b), true))
{
    m_error.setUnderlineStyle(QTextCharFormat::WaveUnderline);
    m_error.setUnderlineColor(QColor(0xe0, 0x20, 0x20));
}

NotationHighlighter::~NotationHighlighter() = default;

void NotationHighlighter::setError(int line, int column, const QString &message)
{
    const int oldLine = m_errorLine;
    m_errorLine = line;
    m_errorColumn = column;
    m_error.setToolTip(message);
    for (int l : {oldLine, line})
        if (l > 0)
            rehighlightBlock(document()->findBlockByNumber(l - 1));
}

void NotationHighlighter::highlightBlock(const QString &text)
{
    const QList<Token> tokens = Lexer(text, Lexer::KeepComments).tokens();
    for (qsizetype i = 0; i < tokens.size(); ++i) {
        const Token &t = tokens[i];
        const int start = int(t.offset), length = int(t.length);
        switch (t.kind) {
        case Token::Word:
            if (t.text == QLatin1String("*"))
                setFormat(start, length, m_control);
            else if (t.text.startsWith(QLatin1Char('?')))
                setFormat(start, length, m_variable);
            else if (i + 1 < tokens.size() && tokens[i + 1].kind == Token::LParen)
                setFormat(start, length, m_predicate);
            else if (notation::keyword(t.text) != notation::Keyword::None)
                setFormat(start, length, m_keyword);
            else if (isNumber(t.text))
                setFormat(start, length, m_number);
            break;
        case Token::String:
            setFormat(start, length, m_string);
            break;
        case Token::Comment:
            setFormat(start, length, m_comment);
            break;
        default:
            break;
        }
    }
    if (m_errorLine != currentBlock().blockNumber() + 1)
        return;
    // From the error's column to the end of the token that starts there (at least one character).
    const int from = std::clamp(m_errorColumn - 1, 0, int(std::max<qsizetype>(text.size() - 1, 0)));
    int to = from + 1;
    for (const Token &t : tokens)
        if (t.offset <= from && from < t.offset + t.length)
            to = int(t.offset + t.length);
    for (int c = from; c < std::max(to, from + 1); ++c) {
        QTextCharFormat f = this->format(c);
        f.setUnderlineStyle(m_error.underlineStyle());
        f.setUnderlineColor(m_error.underlineColor());
        f.setToolTip(m_error.toolTip());
        setFormat(c, 1, f);
    }
}

} // namespace sema::ui
