#pragma once

#include <QComboBox>
#include <QIcon>
#include <QVariant>

class QCompleter;

namespace sema::ui {

// An editable combo box for choosing one element by name: the list to browse,
// and completion by any part of the name, ignoring case (Cyrillic too). It
// shows names, never IDs; each item carries its element's key.
class NameChooser final : public QComboBox
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(NameChooser)

public:
    struct Item
    {
        QString name;
        QVariant key;
        QIcon icon;
        QString toolTip;
    };

    explicit NameChooser(QWidget *parent = nullptr);
    ~NameChooser() override;

    // Replaces the items (in the order given), keeping the text being typed.
    void setItems(const QList<Item> &items);
    // The key of the item the text names (exactly, else ignoring case); invalid when none.
    QVariant key() const;
    // Shows the item with this key; an empty text when there is none.
    void setKey(const QVariant &key);
    QString text() const { return currentText(); }
    void setText(const QString &text);
    void setPlaceholderText(const QString &text);

Q_SIGNALS:
    // The user committed a name: Enter, an item picked from the list or from the
    // completion. Sent once per commit, after the text is the chosen one; key is
    // invalid when the text names no item.
    void keyChosen(const QVariant &key);

private:
    void scheduleCommit();

    QCompleter *m_completer;
    bool m_commitPending = false;
};

} // namespace sema::ui
