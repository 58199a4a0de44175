#include "widgets/example_routines.h"

#include "devices/data_dir.h"

#include <QCollator>
#include <QCoreApplication>
#include <QDir>

#include <algorithm>
#include <iterator>

namespace bath {
namespace {

// Titles live here rather than in the files so that Qt Linguist translates them with every other text
// (translations/*.ts); the routine files stay in the format the engine and the CLI read.
struct KnownExample {
  const char* file_name;
  const char* title;
};
constexpr KnownExample kKnownExamples[] = {
    {"back-waves.bathroutine", QT_TRANSLATE_NOOP("bath::Examples", "Back with waves")},
    {"back-sensitive-area.bathroutine", QT_TRANSLATE_NOOP("bath::Examples", "Back with a sensitive area")},
};

}  // namespace

QString examplesDir() { return QString::fromStdString((dataDir() / "examples").string()); }

QString exampleTitle(const QString& file_name) {
  const auto known = std::find_if(std::begin(kKnownExamples), std::end(kKnownExamples),
                                  [&](const KnownExample& e) { return file_name == QLatin1String(e.file_name); });
  if (known == std::end(kKnownExamples)) return {};
  return QCoreApplication::translate("bath::Examples", known->title);
}

QVector<ExampleRoutine> installedExamples() {
  QVector<ExampleRoutine> examples;
  const QDir dir(examplesDir());
  for (const QFileInfo& file : dir.entryInfoList({QStringLiteral("*.bathroutine")}, QDir::Files | QDir::Readable)) {
    const QString title = exampleTitle(file.fileName());
    examples.append({file.absoluteFilePath(), title.isEmpty() ? file.completeBaseName() : title});
  }
  QCollator collator;
  std::sort(examples.begin(), examples.end(),
            [&](const ExampleRoutine& a, const ExampleRoutine& b) { return collator.compare(a.title, b.title) < 0; });
  return examples;
}

}  // namespace bath
