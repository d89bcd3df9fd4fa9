#include "elementform.h"

#include "document.h"
#include "formutil.h"

#include <QLabel>
#include <QLineEdit>
#include <QPointer>
#include <QVBoxLayout>

#include <utility>
#include <vector>

namespace sema::ui {

ElementForm::ElementForm(const QString &kind, const QString &descPlaceholder, QWidget *parent)
    : QWidget(parent)
    , m_message(new QLabel(this))
    , m_body(new QVBoxLayout)
    , m_name(new QLineEdit(this))
    , m_desc(new QLineEdit(this))
{
    m_table = kind.left(1).toUpper() + kind.mid(1) + QLatin1Char('s');
    m_name->setObjectName(kind + QStringLiteral("Name"));
    m_desc->setObjectName(kind + QStringLiteral("Desc"));
    m_desc->setMaxLength(255); // the robot's column
    m_desc->setPlaceholderText(descPlaceholder);
    // Only what the user typed: a field that lost the focus before a refresh caught up
    // with an undo would otherwise record its stale text again.
    connect(m_name, &QLineEdit::editingFinished, this, [this] { applyField(m_name); });
    connect(m_desc, &QLineEdit::editingFinished, this, [this] { applyField(m_desc); });

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_message->setObjectName(QStringLiteral("formMessage"));
    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_message->setStyleSheet(
        QStringLiteral("QLabel { background: #fde8e8; color: #8a1c1c; border: 1px solid #f3b4b4; "
                       "border-radius: 3px; padding: 4px 6px; }"));
    m_message->hide();
    layout->addWidget(m_message);
    layout->addLayout(m_body, 1);
}

ElementForm::~ElementForm()
{
    // Closing the window while a field has the focus sends editingFinished while the
    // children are destroyed, after the derived form is gone: nothing may answer it.
    for (QObject *child : findChildren<QObject *>())
        child->disconnect(this);
}

void ElementForm::setDocument(Document *document)
{
    m_document = document;
    m_id = 0;
    clearMessage();
}

void ElementForm::showElement(Id id)
{
    if (id != m_id) {
        clearMessage();
        clearInput();
    }
    m_id = id;
    refresh();
}

void ElementForm::applyField(QLineEdit *field)
{
    if (!field->isModified() || !m_document)
        return;
    const QPointer<ElementForm> alive(this);
    model().expectBasis(m_basis);
    if (field == m_name)
        applyName();
    else
        applyDesc();
    if (!alive || !m_document)
        return;
    model().clearBasis();
    // What the user sees now (their edit, or the other client's row with the
    // refusal above it) is what a next attempt is based on.
    m_basis = model().basisOf(m_table, m_id);
}

bool ElementForm::perform(const Result<Edit> &edit)
{
    if (!m_document)
        return false;
    const Status s = m_document->perform(edit);
    if (s) {
        clearMessage();
        return true;
    }
    showMessage(s.error());
    // A refused name or description stays as typed, for the user to correct.
    std::vector<std::pair<QLineEdit *, QString>> typed;
    for (QLineEdit *field : {m_name, m_desc})
        if (field->isModified())
            typed.emplace_back(field, field->text());
    refresh();
    for (const auto &[field, text] : typed) {
        field->setText(text);
        field->setModified(true);
        if (field->hasFocus())
            field->selectAll();
    }
    return false;
}

void ElementForm::startRename()
{
    m_name->setFocus(Qt::ShortcutFocusReason);
    m_name->selectAll();
}

bool ElementForm::focusField(const check::Field &field)
{
    if (field.part == check::Part::Name) {
        startRename();
        return true;
    }
    if (field.part == check::Part::Desc) {
        m_desc->setFocus(Qt::OtherFocusReason);
        m_desc->selectAll();
        return true;
    }
    return focusPart(field);
}

void ElementForm::showNameAndDesc(const QString &name, const QString &desc)
{
    const bool readOnly = !m_document || m_document->isReadOnly();
    const auto typing = [](const QLineEdit *field) {
        return field->hasFocus() && field->isModified();
    };
    if (m_document && !typing(m_name) && !typing(m_desc))
        m_basis = model().basisOf(m_table, m_id);
    for (auto [field, text] : {std::pair{m_name, name}, std::pair{m_desc, desc}}) {
        field->setReadOnly(readOnly);
        // Text being typed is the user's until Enter or leaving the field, even
        // when another program changed the element meanwhile.
        if (field->text() != text && !(field->hasFocus() && field->isModified()))
            field->setText(text);
    }
}

Model &ElementForm::model() const
{
    return m_document->model();
}

void ElementForm::showMessage(const QString &message)
{
    const QString sentence = m_document ? m_document->sentence(message) : message;
    m_message->setText(sentence);
    m_message->show();
}

void ElementForm::revealMessage(QWidget *near)
{
    // After the editor has laid the form out again with the line shown.
    QMetaObject::invokeMethod(
        this,
        [this, near = QPointer<QWidget>(near)] {
            if (near)
                form::ensureVisible(near);
            form::ensureVisible(m_message);
        },
        Qt::QueuedConnection);
}

void ElementForm::clearMessage()
{
    m_message->clear();
    m_message->hide();
}

} // namespace sema::ui
