#include "language.h"

#include <QCoreApplication>
#include <QLocale>

namespace finlab::ui {

Language::Language(QObject* parent) : QObject(parent) {}

Language::~Language()
{
    if (installed_)
        QCoreApplication::removeTranslator(&translator_);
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
    if (code != QLatin1String("en") && translator_.load(QStringLiteral(":/i18n/finlab_%1.qm").arg(code))) {
        QCoreApplication::installTranslator(&translator_);
        installed_ = true;
    } else {
        code = "en";  // the source strings; removing the translator has told the widgets
    }
    current_ = code;
    return code;
}

}  // namespace finlab::ui
