// Every user-visible string of the console has a Chinese translation: lupdate
// scans gui/ afresh, and each string it finds must be translated (finished,
// not empty, with the same %-placeholders and an accelerator where the source
// has one) in translations/classmate_zh_CN.ts; and the translator the console
// installs finds them under the namespaced class names Qt looks them up by.

#include <gtest/gtest.h>

#include <QCoreApplication>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <map>
#include <set>

#include "gui/detection_markers.h"
#include "gui/language.h"

namespace classmate::gui {
namespace {

struct Entry {
  QString translation;
  bool finished = false;
};
using Catalogue = std::map<std::pair<QString, QString>, Entry>;  // (context, source)

Catalogue ReadTs(const QString& path, QString* error) {
  Catalogue out;
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) {
    *error = "cannot read " + path;
    return out;
  }
  QXmlStreamReader xml(&file);
  QString context, source;
  Entry entry;
  while (!xml.atEnd()) {
    xml.readNext();
    if (!xml.isStartElement()) {
      if (xml.isEndElement() && xml.name() == QLatin1String("message")) out[{context, source}] = entry;
      continue;
    }
    if (xml.name() == QLatin1String("name")) {
      context = xml.readElementText();
    } else if (xml.name() == QLatin1String("message")) {
      source.clear();
      entry = {};
    } else if (xml.name() == QLatin1String("source")) {
      source = xml.readElementText();
    } else if (xml.name() == QLatin1String("translation")) {
      const QString type = xml.attributes().value("type").toString();
      entry.finished = type.isEmpty();
      entry.translation = xml.readElementText(QXmlStreamReader::IncludeChildElements);
    }
  }
  if (xml.hasError()) *error = path + ": " + xml.errorString();
  return out;
}

std::multiset<QString> Placeholders(const QString& s) {
  std::multiset<QString> out;
  QRegularExpressionMatchIterator it = QRegularExpression("%L?(\\d+|n)").globalMatch(s);
  while (it.hasNext()) out.insert(it.next().captured(0));
  return out;
}

bool HasAccelerator(const QString& s) { return s.contains(QRegularExpression("&[^&\\s]")); }

TEST(Translations, EveryUserVisibleStringHasAFinishedChineseTranslation) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString fresh = dir.filePath("scan_zh_CN.ts");
  QProcess lupdate;
  lupdate.setWorkingDirectory(CLASSMATE_SOURCE_DIR);
  lupdate.start(CLASSMATE_LUPDATE, {"-silent", "-no-obsolete", "-locations", "none", "gui", "-ts", fresh});
  ASSERT_TRUE(lupdate.waitForFinished(120000)) << "lupdate did not finish";
  ASSERT_EQ(lupdate.exitCode(), 0) << lupdate.readAllStandardError().toStdString();

  QString error;
  const Catalogue scanned = ReadTs(fresh, &error);
  ASSERT_TRUE(error.isEmpty()) << error.toStdString();
  const Catalogue committed = ReadTs(CLASSMATE_SOURCE_DIR "/translations/classmate_zh_CN.ts", &error);
  ASSERT_TRUE(error.isEmpty()) << error.toStdString();
  ASSERT_GT(scanned.size(), 100u) << "lupdate found too few strings: did it scan gui/?";

  int missing = 0;
  for (const auto& [key, unused] : scanned) {
    const auto it = committed.find(key);
    const std::string where = key.first.toStdString() + ": \"" + key.second.toStdString() + "\"";
    if (it == committed.end() || !it->second.finished || it->second.translation.trimmed().isEmpty()) {
      ADD_FAILURE() << "not translated: " << where
                    << " (run lupdate -no-obsolete -locations relative gui -ts translations/classmate_zh_CN.ts)";
      ++missing;
      continue;
    }
    EXPECT_EQ(Placeholders(it->second.translation), Placeholders(key.second)) << "placeholders differ: " << where;
    if (HasAccelerator(key.second)) {
      EXPECT_TRUE(HasAccelerator(it->second.translation)) << "no accelerator (&): " << where;
    }
  }
  EXPECT_EQ(missing, 0) << missing << " of " << scanned.size() << " strings have no Chinese";
}

TEST(Translations, TheConsolesTranslatorFindsStringsUnderNamespacedClassNames) {
  int argc = 1;
  char name[] = "translation_test";
  char* argv[] = {name, nullptr};
  QCoreApplication app(argc, argv);
  ASSERT_TRUE(InstallLanguage("zh_CN"));
  EXPECT_EQ(CurrentLanguage(), "zh_CN");
  // As tr() in classmate::gui::MainWindow asks for it.
  const QString title = QCoreApplication::translate("classmate::gui::MainWindow", "Classmate console");
  EXPECT_NE(title, "Classmate console");
  // The detector's class names, translated where they are ours.
  EXPECT_EQ(TranslatedClass("child"), QString::fromUtf8("儿童"));
  EXPECT_EQ(TranslatedClass("bicycle"), "bicycle") << "a user's model's own names show as they are";
  EXPECT_FALSE(InstallLanguage("xx_XX"));  // not ours: nothing changes
  EXPECT_EQ(CurrentLanguage(), "zh_CN");
  ASSERT_TRUE(InstallLanguage("en"));
  EXPECT_EQ(QCoreApplication::translate("classmate::gui::MainWindow", "Classmate console"), "Classmate console");
}

}  // namespace
}  // namespace classmate::gui
