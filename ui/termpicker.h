#pragma once

#include "model/types.h"

#include <QLineEdit>

#include <functional>
#include <optional>

class QCompleter;
class QStringListModel;

namespace sema::ui {

class Document;

// A line edit for choosing one term by name, with completion that offers only
// the terms that fit: the slot's type and the terms below it, or whatever the
// caller's filter accepts. It shows names, never IDs; matching is by any part
// of the name, ignoring case (Cyrillic too).
class TermPicker final : public QLineEdit
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(TermPicker)

public:
    explicit TermPicker(QWidget *parent = nullptr);
    ~TermPicker() override;

    // Offers the terms that fit type (the type itself and everything below it);
    // type 0 offers every term. accept, when given, narrows it further.
    void setCandidates(const Document *document,
                       Id type = 0,
                       const std::function<bool(Id)> &accept = {});
    // The term named by the text, when it is one of the candidates.
    std::optional<Id> term() const;
    void setTerm(Id term);
    // Why the text names no candidate, for the caller's message; empty when it does.
    QString problem() const;

Q_SIGNALS:
    // Enter, or a completion chosen, with a valid term.
    void termChosen(sema::Id term);

protected:
    void focusInEvent(QFocusEvent *event) override;

private:
    void choose();
    // Reads the candidates on first use: a model of 100k terms costs nothing until then.
    void populate() const;

    const Document *m_document = nullptr;
    std::function<bool(Id)> m_accept;
    mutable bool m_populated = false;
    mutable QHash<QString, Id> m_candidates;
    QStringListModel *m_names;
    QCompleter *m_completer;
    Id m_type = 0;
};

} // namespace sema::ui
