#pragma once
// The user interface language: English (the source strings) or Spanish, from the system locale
// or as chosen in the settings. The translations are embedded (qt_add_translations); switching
// installs the translator, and every panel retranslates itself on QEvent::LanguageChange.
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
    bool installed_ = false;
    QString current_ = "en";
};

}  // namespace finlab::ui
