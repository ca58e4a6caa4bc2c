#include "gui/language.h"

#include <QCoreApplication>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

#include <memory>

// The resource file gui/translations.qrc (generated into the build tree).
static void InitTranslationResources() { Q_INIT_RESOURCE(classmate_translations); }

namespace classmate::gui {

namespace {

constexpr char kNamespace[] = "classmate::gui::";

class ContextTranslator : public QTranslator {
 public:
  QString translate(const char* context, const char* source, const char* disambiguation, int n) const override {
    QByteArray bare(context ? context : "");
    if (bare.startsWith(kNamespace)) bare.remove(0, static_cast<int>(sizeof(kNamespace) - 1));
    return QTranslator::translate(bare.constData(), source, disambiguation, n);
  }
};

std::unique_ptr<ContextTranslator>& Installed() {
  static std::unique_ptr<ContextTranslator> translator;
  return translator;
}

QString& Current() {
  static QString code = "en";
  return code;
}

}  // namespace

std::vector<Language> AvailableLanguages() {
  return {{"en", "English"}, {"zh_CN", QString::fromUtf8("中文（简体）")}};
}

bool InstallLanguage(const QString& code) {
  if (code == Current()) return true;
  std::unique_ptr<ContextTranslator> next;
  if (code != "en") {
    InitTranslationResources();
    next = std::make_unique<ContextTranslator>();
    if (!next->load(":/i18n/classmate_" + code + ".qm")) return false;
  }
  if (Installed()) QCoreApplication::removeTranslator(Installed().get());
  Installed() = std::move(next);
  if (Installed()) QCoreApplication::installTranslator(Installed().get());
  Current() = code;
  return true;
}

QString CurrentLanguage() { return Current(); }

QString SavedLanguage() {
  const QString saved = QSettings().value("language").toString();
  for (const Language& l : AvailableLanguages()) {
    if (l.code == saved) return saved;
  }
  return QLocale::system().name().startsWith("zh") ? "zh_CN" : "en";
}

void SaveLanguage(const QString& code) { QSettings().setValue("language", code); }

}  // namespace classmate::gui
