#include "parser.h"

#include "notation/keywords.h"
#include "notation/lexer.h"

#include <QCoreApplication>

namespace sema::notation {

namespace {

// "file:line:column", or "line:column" for text that is no file (one element in the editor).
QString place(const QString &file, const Pos &p)
{
    const QString lc = QStringLiteral("%1:%2").arg(p.line).arg(p.column);
    return file.isEmpty() ? lc : file + QLatin1Char(':') + lc;
}

class Parser
{
    Q_DECLARE_TR_FUNCTIONS(Notation)

public:
    Parser(QList<Token> tokens, QString file)
        : m_tokens(std::move(tokens))
        , m_file(std::move(file))
    {}

    Result<Document> document();
    Result<FactAst> singleFact();

private:
    struct Failure
    {
        QString message;
    };

    const Token &peek(int ahead = 0) const
    {
        const qsizetype k = qMin(m_pos + ahead, m_tokens.size() - 1);
        return m_tokens[k];
    }
    const Token &take() { return m_tokens[qMin(m_pos++, m_tokens.size() - 1)]; }
    bool atHeader() const
    {
        return peek().kind == Token::Word && peek(1).kind == Token::Colon &&
               isHeader(keyword(peek().text));
    }
    // `(` Keyword `:` — the start of a section of a rule, plan or task.
    bool atSection() const
    {
        return peek().kind == Token::LParen && peek(1).kind == Token::Word &&
               peek(2).kind == Token::Colon;
    }
    bool atEnd() const { return peek().kind == Token::End; }
    // Any `word:` ends a block of entries: a known header starts the next
    // element, an unknown one is reported as such by document().
    bool atBlockEnd() const
    {
        return atEnd() || (peek().kind == Token::Word && peek(1).kind == Token::Colon);
    }

    QString where(const Pos &p) const { return place(m_file, p); }
    static QString describe(const Token &t)
    {
        switch (t.kind) {
        case Token::Word:
            return QStringLiteral("'%1'").arg(t.text);
        case Token::String:
            return tr("a quoted string");
        case Token::End:
            return tr("the end of the file");
        default:
            return QStringLiteral("'%1'").arg(t.text);
        }
    }
    [[noreturn]] void fail(const Token &t, const QString &expected) const
    {
        throw Failure{QStringLiteral("%1: %2").arg(
            where(t.pos), tr("found %1, expected %2").arg(describe(t), expected))};
    }
    void warn(const Pos &p, const QString &message)
    {
        m_doc.warnings << QStringLiteral("%1: %2").arg(where(p), message);
    }
    Token expect(Token::Kind kind, const QString &expected)
    {
        if (peek().kind != kind)
            fail(peek(), expected);
        return take();
    }
    Name name(const QString &expected)
    {
        if (peek().kind != Token::Word && peek().kind != Token::String)
            fail(peek(), expected);
        const Token &t = take();
        return {t.text, t.pos};
    }
    bool isVariable(const Token &t) const
    {
        return t.kind == Token::Word && t.text.startsWith(QLatin1Char('?'));
    }
    int number(const QString &expected)
    {
        const Token t = peek();
        bool ok = false;
        const int v = t.kind == Token::Word ? t.text.toInt(&ok) : 0;
        if (!ok)
            fail(t, expected);
        take();
        return v;
    }
    // A description: a quoted string on the same line as what it describes.
    std::optional<QString> sameLineDesc()
    {
        if (peek().kind == Token::String && !peek().lineStart)
            return take().text;
        return std::nullopt;
    }
    // Closes a section: ')' or, leniently as the paper prints some rules, the start of
    // the next section or the end of the element.
    void closeSection(const Token &open)
    {
        if (peek().kind == Token::RParen) {
            take();
            return;
        }
        if (atSection() || atHeader() || atEnd()) {
            warn(peek().pos,
                 tr("the section opened at line %1 is not closed; ')' assumed before %2")
                     .arg(open.pos.line)
                     .arg(describe(peek())));
            return;
        }
        fail(peek(), tr("')' closing the section opened at line %1").arg(open.pos.line));
    }
    bool sectionEnds() const
    {
        return peek().kind == Token::RParen || atSection() || atHeader() || atEnd();
    }

    FactAst fact(bool allowValidity, bool allowControl);
    QList<FactAst> facts(bool allowControl);
    void terms();
    void predicates();
    void group();
    void props();
    void rule(int type);
    void plan();
    void task();
    QList<Name> nameList(const QString &expected);
    Keyword sectionKeyword(Token &open);

    QList<Token> m_tokens;
    qsizetype m_pos = 0;
    QString m_file;
    Document m_doc;
};

FactAst Parser::fact(bool allowValidity, bool allowControl)
{
    FactAst f;
    f.pos = peek().pos;
    Name first = name(tr("a fact such as _НАХОДИТСЯ-В_(Стол, Кабинет)"));
    if (peek().kind == Token::Word && keyword(peek().text) == Keyword::Is && allowValidity) {
        take();
        f.isClassification = true;
        f.terms << first << name(tr("the superclass after 'это'"));
    } else {
        f.predicate = first;
        expect(Token::LParen, tr("'(' after the predicate name %1").arg(first.text));
        if (peek().kind != Token::RParen) {
            for (;;) {
                f.terms << name(tr("a term"));
                if (peek().kind == Token::Comma) {
                    take();
                    continue;
                }
                break;
            }
        }
        expect(Token::RParen, tr("',' or ')' in the terms of %1").arg(first.text));
    }
    if (allowControl && peek().kind == Token::Word && peek().text == QLatin1String("*")) {
        take();
        f.control = true;
    }
    if (allowValidity && peek().kind == Token::Colon) {
        take();
        const Token t = peek();
        const int v = number(tr("a validity 0..100 after ':'"));
        if (v < 0 || v > 100)
            fail(t, tr("a validity 0..100"));
        f.validity = v;
    }
    return f;
}

QList<FactAst> Parser::facts(bool allowControl)
{
    QList<FactAst> out;
    while (!sectionEnds())
        out << fact(false, allowControl);
    return out;
}

QList<Name> Parser::nameList(const QString &expected)
{
    QList<Name> out;
    if (peek().kind == Token::RParen)
        return out;
    for (;;) {
        out << name(expected);
        if (peek().kind != Token::Comma)
            break;
        take();
        if (peek().kind == Token::RParen) // trailing comma
            break;
    }
    return out;
}

void Parser::terms()
{
    Name previous; // one entry per line is the rule; two are usually a name with a space
    while (!atBlockEnd()) {
        TermAst t;
        t.name = name(tr("a term name"));
        if (!previous.text.isEmpty() && previous.pos.line == t.name.pos.line)
            warn(t.name.pos, tr("'%1' starts a second term on the line of '%2'; a name with "
                                "spaces is written in quotes (\"%2 %1\")")
                                 .arg(t.name.text, previous.text));
        previous = t.name;
        if (peek().kind == Token::Word && keyword(peek().text) == Keyword::Is) {
            take();
            for (;;) {
                t.parents << name(tr("a superclass after 'это'"));
                if (peek().kind != Token::Comma)
                    break;
                take();
            }
        }
        t.desc = sameLineDesc();
        m_doc.terms << t;
    }
}

void Parser::predicates()
{
    while (!atBlockEnd()) {
        PredicateAst p;
        p.type = name(tr("a predicate type (Свойство, Классификация, Состояние, Позиция, "
                         "Принадлежность)"));
        p.name = name(tr("a predicate name after its type"));
        expect(Token::LParen, tr("'(' and the slots of %1").arg(p.name.text));
        p.slots = nameList(tr("a slot type-term"));
        expect(Token::RParen, tr("',' or ')' in the slots of %1").arg(p.name.text));
        p.desc = sameLineDesc();
        m_doc.predicates << p;
    }
}

void Parser::group()
{
    GroupAst g;
    g.name = name(tr("a group name"));
    g.desc = sameLineDesc();
    while (!atBlockEnd())
        g.facts << fact(true, false);
    m_doc.groups << g;
}

void Parser::props()
{
    while (!atBlockEnd()) {
        const Token t = peek();
        FactAst f = fact(true, false);
        if (f.validity)
            fail(t, tr("a prop without validity (props in no group have none)"));
        m_doc.ungroupedProps << f;
    }
}

Keyword Parser::sectionKeyword(Token &open)
{
    open = expect(Token::LParen, tr("'(' and a section"));
    const Token kw = peek();
    take();
    expect(Token::Colon, tr("':' after the section name"));
    return keyword(kw.text);
}

void Parser::rule(int type)
{
    RuleAst r;
    r.type = type;
    r.pos = peek().pos;
    r.name = name(tr("the rule's name"));
    while (peek().kind == Token::LParen) {
        const Token kwToken = peek(1);
        Token open;
        const Keyword k = sectionKeyword(open);
        switch (k) {
        case Keyword::Parameters: {
            if (peek().kind != Token::RParen) {
                for (;;) {
                    if (isVariable(peek()))
                        fail(peek(), tr("the parameter's type before %1").arg(peek().text));
                    ParamAst p;
                    p.type = name(tr("a parameter: Type ?name, or a constant term"));
                    if (isVariable(peek()))
                        p.var = take().text;
                    r.params << p;
                    if (peek().kind != Token::Comma)
                        break;
                    take();
                    if (peek().kind == Token::RParen)
                        break;
                }
            }
            closeSection(open);
            break;
        }
        case Keyword::Precondition:
        case Keyword::EffectAdd:
        case Keyword::EffectDel: {
            const int sec = k == Keyword::Precondition ? 0 : k == Keyword::EffectAdd ? 1 : 2;
            while (!sectionEnds()) {
                StatementAst st;
                st.predicate =
                    name(tr("a statement such as _НАХОДИТСЯ-В_(Объект ?r, Помещение ?x)"));
                expect(Token::LParen, tr("'(' after %1").arg(st.predicate.text));
                if (peek().kind != Token::RParen) {
                    for (;;) {
                        ArgAst a;
                        a.pos = peek().pos;
                        if (isVariable(peek())) {
                            a.var = take().text;
                        } else {
                            a.term = name(tr("a term, or Type ?variable"));
                            if (isVariable(peek()))
                                a.var = take().text;
                        }
                        st.args << a;
                        if (peek().kind != Token::Comma)
                            break;
                        take();
                    }
                }
                expect(Token::RParen, tr("',' or ')' in %1").arg(st.predicate.text));
                r.sections[sec] << st;
            }
            closeSection(open);
            break;
        }
        case Keyword::Threshold:
        case Keyword::Probability: {
            const Token t = peek();
            const int v = number(tr("a number 0..100"));
            if (v < 0 || v > 100)
                fail(t, tr("a number 0..100"));
            (k == Keyword::Threshold ? r.threshold : r.probability) = v;
            closeSection(open);
            break;
        }
        case Keyword::Description:
            r.desc = expect(Token::String, tr("a quoted description")).text;
            closeSection(open);
            break;
        default:
            fail(kwToken, tr("a rule section (Параметры, Предусловие, Эффект+, Эффект-, Порог, "
                             "Вероятность, Описание)"));
        }
    }
    m_doc.rules << r;
}

void Parser::plan()
{
    ScriptAst s;
    s.name = name(tr("the plan's name"));
    while (peek().kind == Token::LParen) {
        const Token kwToken = peek(1);
        Token open;
        bool isNumber = false;
        const int no = kwToken.text.toInt(&isNumber);
        const Keyword k = sectionKeyword(open);
        if (isNumber && kwToken.kind == Token::Word) {
            StepAst st;
            st.no = no;
            st.pos = kwToken.pos;
            if (peek().kind == Token::Word && keyword(peek().text) == Keyword::Plan &&
                peek(1).kind == Token::Colon) {
                take();
                take();
                st.isScript = true;
                st.action = name(tr("the sub-plan's name"));
            } else {
                st.action = name(tr("an action such as Движение-РБ-в_от_до_(…), or План: Name"));
                expect(Token::LParen, tr("'(' and the terms of action %1").arg(st.action.text));
                st.terms = nameList(tr("a term"));
                expect(Token::RParen, tr("',' or ')' in the terms of %1").arg(st.action.text));
            }
            st.facts = facts(true);
            closeSection(open);
            s.steps << st;
            continue;
        }
        switch (k) {
        case Keyword::Precondition:
            s.precondition = facts(true);
            closeSection(open);
            break;
        case Keyword::Description:
            s.desc = expect(Token::String, tr("a quoted description")).text;
            closeSection(open);
            break;
        default:
            fail(kwToken, tr("a plan section (Предусловие, a step number, Описание)"));
        }
    }
    m_doc.scripts << s;
}

void Parser::task()
{
    TaskAst t;
    t.name = name(tr("the task's name"));
    t.desc = sameLineDesc();
    while (peek().kind == Token::LParen) {
        const Token kwToken = peek(1);
        Token open;
        const Keyword k = sectionKeyword(open);
        switch (k) {
        case Keyword::Context:
            t.context = nameList(tr("a group name"));
            break;
        case Keyword::Goal:
            t.goal = facts(false);
            break;
        case Keyword::Expect: {
            const Token w = peek();
            const Keyword e = w.kind == Token::Word ? keyword(w.text) : Keyword::None;
            if (e != Keyword::ExpectPlan && e != Keyword::ExpectNoPlan)
                fail(w, tr("план or нет-плана"));
            take();
            t.expectPlan = e == Keyword::ExpectPlan;
            break;
        }
        case Keyword::MaxSteps:
            t.maxSteps = number(tr("a number of steps"));
            break;
        case Keyword::MinValidity:
            t.minValidity = number(tr("a validity 0..100"));
            break;
        case Keyword::MinSuccess:
            t.minSuccess = number(tr("a success rate in percent"));
            break;
        case Keyword::Runs:
            t.runs = number(tr("a number of runs"));
            break;
        case Keyword::Description:
            t.desc = expect(Token::String, tr("a quoted description")).text;
            break;
        default:
            fail(kwToken, tr("a task section (Контекст, Цель, Ожидание, Макс-шагов, "
                             "Мин-достоверность, Мин-успех, Прогонов, Описание)"));
        }
        closeSection(open);
    }
    m_doc.tasks << t;
}

Result<Document> Parser::document()
{
    m_doc.file = m_file;
    try {
        while (!atEnd()) {
            if (!atHeader()) {
                if (peek().kind == Token::Word && peek(1).kind == Token::Colon)
                    fail(peek(), tr("a section header (Термы:, Предикаты:, Группа:, "
                                    "Высказывания:, Логика:, Действие:, Событие:, План:, "
                                    "Задача:)"));
                fail(peek(), tr("a section header such as Термы: or Действие:"));
            }
            const Keyword k = keyword(take().text);
            take(); // ':'
            switch (k) {
            case Keyword::Terms:
                terms();
                break;
            case Keyword::Predicates:
                predicates();
                break;
            case Keyword::Group:
                group();
                break;
            case Keyword::Props:
                props();
                break;
            case Keyword::Logic:
                rule(1);
                break;
            case Keyword::Action:
                rule(2);
                break;
            case Keyword::Event:
                rule(3);
                break;
            case Keyword::Plan:
                plan();
                break;
            case Keyword::Task:
                task();
                break;
            default:
                break;
            }
            if (!atHeader() && !atEnd())
                fail(peek(),
                     peek(1).kind == Token::Colon
                         ? tr("a section header (Термы:, Предикаты:, Группа:, Высказывания:, "
                              "Логика:, Действие:, Событие:, План:, Задача:)")
                         : tr("the next section header or the end of the file"));
        }
    } catch (const Failure &f) {
        return Error{f.message};
    }
    return m_doc;
}

Result<FactAst> Parser::singleFact()
{
    try {
        FactAst f = fact(false, false);
        if (!atEnd())
            fail(peek(), tr("the end of the fact"));
        return f;
    } catch (const Failure &f) {
        return Error{f.message};
    }
}

} // namespace

Result<Document> parse(const QString &text, const QString &fileName)
{
    Lexer lexer(text);
    QList<Token> tokens = lexer.tokens();
    if (!lexer.error().isEmpty())
        return Error{place(fileName, lexer.errorPos()) + QStringLiteral(": ") + lexer.error()};
    return Parser(std::move(tokens), fileName).document();
}

Result<FactAst> parseFact(const QString &text)
{
    Lexer lexer(text);
    QList<Token> tokens = lexer.tokens();
    if (!lexer.error().isEmpty())
        return Error{
            QStringLiteral("column %1: %2").arg(lexer.errorPos().column).arg(lexer.error())};
    Result<FactAst> r = Parser(std::move(tokens), QStringLiteral("goal")).singleFact();
    return r;
}

} // namespace sema::notation
