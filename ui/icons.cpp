#include "icons.h"

#include "model/types.h"

#include <QHash>

namespace sema::ui {

namespace {

QIcon load(const char *name)
{
    // Icons are cached: a tree asks for one per visible row on every repaint.
    static QHash<QString, QIcon> cache;
    const QString path = QStringLiteral(":/icons/%1.svg").arg(QLatin1String(name));
    auto it = cache.find(path);
    if (it == cache.end())
        it = cache.insert(path, QIcon(path));
    return *it;
}

} // namespace

QIcon Icons::app()
{
    static const QIcon icon(QStringLiteral(":/sema.svg"));
    return icon;
}

QIcon Icons::typeTerm()
{
    return load("term-type");
}

QIcon Icons::constantTerm()
{
    return load("term-constant");
}

QIcon Icons::predicate()
{
    return load("predicate");
}

QIcon Icons::group()
{
    return load("group");
}

QIcon Icons::rules()
{
    return load("rule");
}

QIcon Icons::rule(int ruleTypeId)
{
    switch (static_cast<RuleType>(ruleTypeId)) {
    case RuleType::Logic:
        return load("rule-logic");
    case RuleType::Action:
        return load("rule-action");
    case RuleType::Event:
        return load("rule-event");
    }
    return rules();
}

QIcon Icons::script()
{
    return load("script");
}

QIcon Icons::task()
{
    return load("task");
}

} // namespace sema::ui
