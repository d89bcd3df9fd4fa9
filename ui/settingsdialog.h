#pragma once

#include <QDialog>

class QComboBox;
class QLineEdit;

namespace sema::ui {

// Preferences: the name written to RecUser with every edit, and the language
// of the interface (the system's, English or Russian; used from the next start).
class SettingsDialog final : public QDialog
{
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(SettingsDialog)

public:
    explicit SettingsDialog(QWidget *parent = nullptr);
    ~SettingsDialog() override;

    void accept() override;

    // RecUser: the setting, else the login name.
    static QString userName();
    // "en", "ru", or empty for the system's language.
    static QString language();
    // The locale the interface uses: the setting's, else the system's.
    static QLocale uiLocale();

    QLineEdit *userEdit() const { return m_user; }
    QComboBox *languageCombo() const { return m_language; }

private:
    QLineEdit *m_user;
    QComboBox *m_language;
};

} // namespace sema::ui
