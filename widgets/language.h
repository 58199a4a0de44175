// The user-interface language: English, Greek, German or Italian, chosen from the system locale or from
// the Language menu (remembered in the settings). Switching installs a new translator; open windows
// receive QEvent::LanguageChange and rebuild their texts.
#pragma once

#include <QString>
#include <QVector>

namespace bath {

struct LanguageChoice {
  QString code;  // "" = follow the system, else "en", "el", "de", "it"
  QString native_name;
};

QVector<LanguageChoice> availableLanguages();
// The saved choice ("" when following the system).
QString savedLanguage();
// Installs the translation for `code` ("" = system locale), saves the choice, returns the language used.
QString applyLanguage(const QString& code, bool remember = true);

}  // namespace bath
