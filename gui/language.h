#pragma once
// The console's languages: English (the source strings) and Simplified
// Chinese (translations/classmate_zh_CN.ts, compiled by lrelease at build
// and embedded). Installing one sends every window a LanguageChange event;
// MainWindow then builds its widgets again in the new language.
//
// Qt Linguist 5.15's lupdate does not parse C++17's `namespace a::b {`, so it
// files our tr() strings under the bare class name ("MainWindow") while
// Qt looks them up under the meta-object's name ("classmate::gui::MainWindow");
// the installed translator drops the namespace before it looks.

#include <QString>
#include <vector>

namespace classmate::gui {

struct Language {
  QString code;         ///< "en", "zh_CN"
  QString native_name;  ///< in its own language: "English", "中文（简体）"
};

/// English first.
std::vector<Language> AvailableLanguages();
/// Installs `code`'s translation application-wide (removing the one before);
/// "en" installs none. False, and nothing changes, for a language we do not have.
bool InstallLanguage(const QString& code);
/// The language installed ("en" before any).
QString CurrentLanguage();
/// The language saved in the settings; without one, Chinese on a Chinese
/// system and English otherwise.
QString SavedLanguage();
void SaveLanguage(const QString& code);

}  // namespace classmate::gui
