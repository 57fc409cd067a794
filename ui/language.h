#pragma once
// The user interface language: English (the source strings) or Spanish, from the system locale
// or as chosen in the settings. The translations are embedded (qt_add_translations); switching
// installs the translator, and every panel retranslates itself on QEvent::LanguageChange. Qt's
// own strings (wizard and dialog buttons, file dialogs) come from Qt's translations
// (qt6-translations-l10n), installed beside ours.
#include <QObject>
#include <QTranslator>

namespace finlab::ui {

class Language : public QObject {
    Q_OBJECT
public:
    explicit Language(QObject* parent = nullptr);
    ~Language() override;

    // "" follows the system locale; "en" or "es" forces one. Returns the language now in use.
    QString apply(const QString& choice);
    QString current() const { return current_; }
    static QStringList available() { return {"en", "es"}; }

private:
    QTranslator translator_;
    QTranslator qt_translator_;  // qtbase_CODE.qm from Qt's translations folder
    bool installed_ = false;
    bool qt_installed_ = false;
    QString current_ = "en";
};

}  // namespace finlab::ui
