#include "widgets/language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace bath {
namespace {

const QString kLanguageKey = QStringLiteral("ui/language");

QTranslator& appTranslator() {
  static QTranslator translator;
  return translator;
}

QTranslator& qtTranslator() {
  static QTranslator translator;
  return translator;
}

}  // namespace

QVector<LanguageChoice> availableLanguages() {
  return {{QString(), QCoreApplication::translate("bath::Language", "System language")},
          {QStringLiteral("en"), QStringLiteral("English")},
          {QStringLiteral("el"), QStringLiteral("Ελληνικά")},
          {QStringLiteral("de"), QStringLiteral("Deutsch")},
          {QStringLiteral("it"), QStringLiteral("Italiano")}};
}

QString savedLanguage() { return QSettings().value(kLanguageKey).toString(); }

QString applyLanguage(const QString& code, bool remember) {
  if (remember) QSettings().setValue(kLanguageKey, code);
  const QLocale locale = code.isEmpty() ? QLocale::system() : QLocale(code);
  QLocale::setDefault(locale);
  QCoreApplication::removeTranslator(&appTranslator());
  QCoreApplication::removeTranslator(&qtTranslator());
  QString used = QStringLiteral("en");
  if (appTranslator().load(locale, QStringLiteral("bathassist"), QStringLiteral("_"), QStringLiteral(":/i18n"))) {
    QCoreApplication::installTranslator(&appTranslator());
    used = locale.name().left(2);
  }
  // Qt's own dialogs: Qt's translation where the system has one, else the program's own (Greek).
  if (qtTranslator().load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                          QLibraryInfo::path(QLibraryInfo::TranslationsPath)) ||
      qtTranslator().load(locale, QStringLiteral("qt_dialogs"), QStringLiteral("_"), QStringLiteral(":/i18n")))
    QCoreApplication::installTranslator(&qtTranslator());
  return used;
}

}  // namespace bath
