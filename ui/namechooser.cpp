#include "namechooser.h"

#include <QAbstractItemView>
#include <QCompleter>
#include <QLineEdit>
#include <QSignalBlocker>
#include <QTimer>

namespace sema::ui {

NameChooser::NameChooser(QWidget *parent)
    : QComboBox(parent)
    , m_completer(new QCompleter(this))
{
    setEditable(true);
    // The list is the model's elements: what is typed never becomes an item.
    setInsertPolicy(QComboBox::NoInsert);
    setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    setMinimumContentsLength(12);
    setMaxVisibleItems(16);
    m_completer->setModel(model());
    m_completer->setCaseSensitivity(Qt::CaseInsensitive);
    m_completer->setFilterMode(Qt::MatchContains);
    m_completer->setCompletionMode(QCompleter::PopupCompletion);
    m_completer->setMaxVisibleItems(12);
    setCompleter(m_completer);
    lineEdit()->setClearButtonEnabled(true);

    // Enter in a completion popup reaches the line edit before the completion
    // sets the text, and also activates the completion: commit once, after both.
    connect(this, &QComboBox::activated, this, &NameChooser::scheduleCommit);
    connect(m_completer, qOverload<const QString &>(&QCompleter::activated), this,
            &NameChooser::scheduleCommit);
    connect(lineEdit(), &QLineEdit::returnPressed, this, &NameChooser::scheduleCommit);
}

NameChooser::~NameChooser() = default;

void NameChooser::scheduleCommit()
{
    if (m_commitPending)
        return;
    m_commitPending = true;
    QTimer::singleShot(0, this, [this] {
        m_commitPending = false;
        Q_EMIT keyChosen(key());
    });
}

void NameChooser::setItems(const QList<Item> &items)
{
    const QString typed = currentText();
    const QSignalBlocker blocker(this);
    clear();
    for (const Item &item : items) {
        addItem(item.icon, item.name, item.key);
        if (!item.toolTip.isEmpty())
            setItemData(count() - 1, item.toolTip, Qt::ToolTipRole);
    }
    setText(typed);
}

QVariant NameChooser::key() const
{
    const QString name = currentText().trimmed();
    if (name.isEmpty())
        return {};
    int found = findText(name, Qt::MatchExactly | Qt::MatchCaseSensitive);
    if (found < 0)
        found = findText(name, Qt::MatchFixedString); // case-insensitive
    return found < 0 ? QVariant() : itemData(found);
}

void NameChooser::setKey(const QVariant &key)
{
    const QSignalBlocker blocker(this);
    const int i = key.isValid() ? findData(key) : -1;
    setCurrentIndex(i);
    setEditText(i < 0 ? QString() : itemText(i));
}

void NameChooser::setText(const QString &text)
{
    const QSignalBlocker blocker(this);
    const int i = findText(text, Qt::MatchExactly | Qt::MatchCaseSensitive);
    setCurrentIndex(i);
    setEditText(text);
}

void NameChooser::setPlaceholderText(const QString &text)
{
    lineEdit()->setPlaceholderText(text);
    QComboBox::setPlaceholderText(text);
}

} // namespace sema::ui
