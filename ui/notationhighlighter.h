#pragma once

#include <QSyntaxHighlighter>
#include <QTextCharFormat>

namespace sema::ui {

// Colours the paper's notation with the core's own lexer, line by line:
// keywords, predicates (a name before "("), variables (?x), numbers, quoted
// text, comments and the control mark *. One error place can be underlined,
// with a wavy line from its column to the end of the token there.
class NotationHighlighter final : public QSyntaxHighlighter
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(NotationHighlighter)

public:
    explicit NotationHighlighter(QTextDocument *document);
    ~NotationHighlighter() override;

    // line and column are 1-based, as in the parser's messages; line 0 clears it.
    void setError(int line, int column, const QString &message);
    int errorLine() const { return m_errorLine; }

protected:
    void highlightBlock(const QString &text) override;

private:
    QTextCharFormat m_keyword, m_predicate, m_variable, m_number, m_string, m_comment, m_control,
        m_error;
    int m_errorLine = 0, m_errorColumn = 0;
};

} // namespace sema::ui
