#include "language.h"

#include <QCoreApplication>
#include <QEvent>
#include <QLibraryInfo>
#include <QLocale>

namespace finlab::ui {

Language::Language(QObject* parent) : QObject(parent) {}

Language::~Language()
{
    if (installed_)
        QCoreApplication::removeTranslator(&translator_);
    if (qt_installed_)
        QCoreApplication::removeTranslator(&qt_translator_);
}

QString Language::apply(const QString& choice)
{
    QString code = choice;
    if (code.isEmpty())
        code = QLocale::system().name().section('_', 0, 0);
    if (!available().contains(code))
        code = "en";
    if (installed_) {
        QCoreApplication::removeTranslator(&translator_);
        installed_ = false;
    }
    if (qt_installed_) {
        QCoreApplication::removeTranslator(&qt_translator_);
        qt_installed_ = false;
    }
    if (code != QLatin1String("en") && translator_.load(QStringLiteral(":/i18n/finlab_%1.qm").arg(code))) {
        QCoreApplication::installTranslator(&translator_);
        installed_ = true;
        if (qt_translator_.load(QStringLiteral("qtbase_%1").arg(code), QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
            QCoreApplication::installTranslator(&qt_translator_);
            qt_installed_ = true;
        }
    } else {
        code = "en";  // the source strings; removing the translator has told the widgets
    }
    // Qt tells the widgets only once the event loop runs, and by a posted event: tell them now.
    QEvent change(QEvent::LanguageChange);
    QCoreApplication::sendEvent(QCoreApplication::instance(), &change);
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LanguageChange);
    current_ = code;
    return code;
}

}  // namespace finlab::ui
