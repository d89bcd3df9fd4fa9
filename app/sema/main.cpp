// The Sema editor: a thin main over sema_ui (DESIGN §1).
#include "icons.h"
#include "mainwindow.h"
#include "settingsdialog.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Sema"));
    QApplication::setApplicationName(QStringLiteral("Sema"));
    QApplication::setApplicationVersion(QStringLiteral(SEMA_VERSION));
    QApplication::setWindowIcon(sema::ui::Icons::app());
    QGuiApplication::setDesktopFileName(QStringLiteral("sema"));

    // English is the source language; sema_ru.qm makes the UI Russian in a Russian locale
    // or when Settings ask for Russian. Qt's own strings (dialog buttons) come from Qt's
    // translations.
    const QLocale uiLocale = sema::ui::SettingsDialog::uiLocale();
    QLocale::setDefault(uiLocale);
    QTranslator qtTranslator, semaTranslator;
    if (qtTranslator.load(uiLocale, QStringLiteral("qtbase"), QStringLiteral("_"),
                          QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QApplication::installTranslator(&qtTranslator);
    // Another language than Russian gets the English plurals ("1 subclass", not "subclass(es)").
    if (semaTranslator.load(uiLocale, QStringLiteral("sema"), QStringLiteral("_"),
                            QStringLiteral(":/i18n")) ||
        semaTranslator.load(QStringLiteral(":/i18n/sema_en.qm")))
        QApplication::installTranslator(&semaTranslator);

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QApplication::translate("main", "The editor of the RB-2 robot's semantic model."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("model"),
                                 QApplication::translate("main", "The model file to open."),
                                 QStringLiteral("[MODEL.db]"));
    parser.process(app);

    sema::ui::MainWindow window;
    window.show();
    const QStringList files = parser.positionalArguments();
    if (!files.isEmpty())
        window.openFile(files.first());
    else
        window.openLastFile();
    return QApplication::exec();
}
