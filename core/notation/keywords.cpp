#include "keywords.h"

#include "model/types.h"

#include <QHash>

namespace sema::notation {

namespace {

struct Spelling
{
    Keyword keyword;
    const char *russian;
    const char *english;
    const char *alsoRussian = nullptr; // accepted, not printed
    const char *alsoEnglish = nullptr;
};

const Spelling spellings[] = {
    {Keyword::Terms, "Термы", "Terms", "Терм", "Term"},
    {Keyword::Predicates, "Предикаты", "Predicates", "Предикат", "Predicate"},
    {Keyword::Group, "Группа", "Group"},
    {Keyword::Props, "Высказывания", "Props", "Высказывание", "Prop"},
    {Keyword::Logic, "Логика", "Logic"},
    {Keyword::Action, "Действие", "Action"},
    {Keyword::Event, "Событие", "Event"},
    {Keyword::Plan, "План", "Plan", "Сценарий", "Script"},
    {Keyword::Task, "Задача", "Task"},
    {Keyword::Parameters, "Параметры", "Parameters"},
    {Keyword::Precondition, "Предусловие", "Precondition"},
    {Keyword::EffectAdd, "Эффект+", "Effect+"},
    {Keyword::EffectDel, "Эффект-", "Effect-"},
    {Keyword::Threshold, "Порог", "Threshold"},
    {Keyword::Probability, "Вероятность", "Probability"},
    {Keyword::Description, "Описание", "Description"},
    {Keyword::Context, "Контекст", "Context"},
    {Keyword::Goal, "Цель", "Goal"},
    {Keyword::Expect, "Ожидание", "Expect"},
    {Keyword::MaxSteps, "Макс-шагов", "Max-steps"},
    {Keyword::MinValidity, "Мин-достоверность", "Min-validity"},
    {Keyword::MinSuccess, "Мин-успех", "Min-success"},
    {Keyword::Runs, "Прогонов", "Runs"},
    {Keyword::Is, "это", "is"},
    {Keyword::ExpectPlan, "план", "plan"},
    {Keyword::ExpectNoPlan, "нет-плана", "no-plan"},
};

const QHash<QString, Keyword> &table()
{
    static const QHash<QString, Keyword> t = [] {
        QHash<QString, Keyword> h;
        for (const Spelling &s : spellings)
            for (const char *w : {s.russian, s.english, s.alsoRussian, s.alsoEnglish})
                if (w)
                    h.insert(QString::fromUtf8(w), s.keyword);
        return h;
    }();
    return t;
}

} // namespace

Keyword keyword(const QString &word)
{
    return table().value(word, Keyword::None);
}

QString spelling(Keyword k, Language lang)
{
    for (const Spelling &s : spellings)
        if (s.keyword == k)
            return QString::fromUtf8(lang == Language::Russian ? s.russian : s.english);
    return {};
}

Keyword ruleHeader(int typeId)
{
    return typeId == int(RuleType::Logic)   ? Keyword::Logic
           : typeId == int(RuleType::Event) ? Keyword::Event
                                            : Keyword::Action;
}

bool isHeader(Keyword k)
{
    switch (k) {
    case Keyword::Terms:
    case Keyword::Predicates:
    case Keyword::Group:
    case Keyword::Props:
    case Keyword::Logic:
    case Keyword::Action:
    case Keyword::Event:
    case Keyword::Plan:
    case Keyword::Task:
        return true;
    default:
        return false;
    }
}

QString englishPredicateType(int typeId)
{
    static const char *const names[] = {"Property", "Classification", "State", "Position",
                                        "Part-of"};
    return typeId >= 1 && typeId <= 5 ? QString::fromLatin1(names[typeId - 1]) : QString();
}

bool isReservedWord(const QString &word)
{
    // Headers are recognised only before ':', which never follows a name, so
    // only the words that can stand where a name does must be quoted.
    return keyword(word) == Keyword::Is;
}

} // namespace sema::notation
