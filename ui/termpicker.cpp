#include "termpicker.h"

#include "document.h"

#include <QCompleter>
#include <QStringListModel>

#include <algorithm>

namespace sema::ui {

TermPicker::TermPicker(QWidget *parent)
    : QLineEdit(parent)
    , m_names(new QStringListModel(this))
    , m_completer(new QCompleter(m_names, this))
{
    m_completer->setCaseSensitivity(Qt::CaseInsensitive);
    m_completer->setFilterMode(Qt::MatchContains);
    m_completer->setCompletionMode(QCompleter::PopupCompletion);
    m_completer->setMaxVisibleItems(12);
    setCompleter(m_completer);
    setClearButtonEnabled(true);
    // activated(QString) comes before the text is set: choose after it is.
    connect(m_completer, qOverload<const QString &>(&QCompleter::activated), this,
            [this](const QString &name) {
                setText(name);
                choose();
            });
    connect(this, &QLineEdit::returnPressed, this, &TermPicker::choose);
}

TermPicker::~TermPicker() = default;

void TermPicker::setCandidates(const Document *document,
                               Id type,
                               const std::function<bool(Id)> &accept)
{
    m_document = document;
    m_type = type;
    m_accept = accept;
    m_populated = false;
    m_candidates.clear();
    m_names->setStringList({});
    if (hasFocus())
        populate();
}

void TermPicker::populate() const
{
    if (m_populated || !m_document)
        return;
    m_populated = true;
    // In the order the list shows them: all terms sorted once per edit by the document.
    QList<Id> ids;
    if (m_type == 0) {
        ids = m_document->termsByName();
    } else {
        ids = m_document->model().descendants(m_type);
        ids.prepend(m_type);
        ids = m_document->sortedByName(std::move(ids));
    }
    QStringList names;
    for (Id id : std::as_const(ids)) {
        if (m_accept && !m_accept(id))
            continue;
        const QString name = m_document->termName(id);
        if (name.isEmpty())
            continue;
        m_candidates.insert(name, id);
        names << name;
    }
    m_names->setStringList(names);
}

void TermPicker::focusInEvent(QFocusEvent *event)
{
    populate();
    QLineEdit::focusInEvent(event);
}

std::optional<Id> TermPicker::term() const
{
    populate();
    auto it = m_candidates.find(text().trimmed());
    if (it == m_candidates.end())
        return std::nullopt;
    return *it;
}

void TermPicker::setTerm(Id term)
{
    setText(m_document ? m_document->termName(term) : QString());
}

QString TermPicker::problem() const
{
    populate();
    const QString name = text().trimmed();
    if (name.isEmpty())
        return tr("Type the name of a term.");
    if (m_candidates.contains(name))
        return {};
    if (!m_document || !m_document->model().termId(name))
        return tr("There is no term “%1”.").arg(name);
    if (m_type != 0)
        return tr("“%1” does not fit here: it is not %2 or below it.")
            .arg(name, m_document->termName(m_type));
    return tr("“%1” cannot be chosen here.").arg(name);
}

void TermPicker::choose()
{
    if (std::optional<Id> t = term())
        Q_EMIT termChosen(*t);
}

} // namespace sema::ui
