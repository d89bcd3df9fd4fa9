#include "settingsdialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QSettings>
#include <QVBoxLayout>

namespace sema::ui {

namespace {

const QString UserKey = QStringLiteral("user/name");
const QString LanguageKey = QStringLiteral("ui/language");

} // namespace

SettingsDialog::SettingsDialog(QWidget *parent)
    : QDialog(parent)
    , m_user(new QLineEdit(this))
    , m_language(new QComboBox(this))
{
    setWindowTitle(tr("Settings"));
    m_user->setObjectName(QStringLiteral("userName"));
    m_user->setText(userName());
    m_user->setMaxLength(64);
    m_user->setToolTip(tr("Written to RecUser of every row you change"));
    m_language->setObjectName(QStringLiteral("language"));
    m_language->addItem(tr("The system's language"), QString());
    m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
    m_language->addItem(QStringLiteral("Русский"), QStringLiteral("ru"));
    m_language->setCurrentIndex(std::max(0, m_language->findData(language())));

    auto *form = new QFormLayout;
    form->addRow(tr("&Your name:"), m_user);
    form->addRow(tr("&Language:"), m_language);
    auto *note = new QLabel(tr("A new language is used from the next start of Sema."), this);
    note->setForegroundRole(QPalette::PlaceholderText);
    note->setWordWrap(true);
    form->addRow(QString(), note);

    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    connect(buttons, &QDialogButtonBox::accepted, this, &SettingsDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &SettingsDialog::reject);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
}

SettingsDialog::~SettingsDialog() = default;

void SettingsDialog::accept()
{
    QSettings settings;
    const QString user = m_user->text().trimmed();
    if (user.isEmpty())
        settings.remove(UserKey);
    else
        settings.setValue(UserKey, user);
    settings.setValue(LanguageKey, m_language->currentData().toString());
    QDialog::accept();
}

QString SettingsDialog::userName()
{
    const QString set = QSettings().value(UserKey).toString();
    if (!set.isEmpty())
        return set;
    for (const char *var : {"USER", "USERNAME", "LOGNAME"})
        if (const QString login = qEnvironmentVariable(var); !login.isEmpty())
            return login;
    return QStringLiteral("sema");
}

QString SettingsDialog::language()
{
    return QSettings().value(LanguageKey).toString();
}

QLocale SettingsDialog::uiLocale()
{
    const QString lang = language();
    return lang.isEmpty() ? QLocale() : QLocale(lang);
}

} // namespace sema::ui
