// The example routines that come with the program (data/examples, installed to
// /usr/share/bathassist/examples): found in the data folder, each with a title in the carer's language.
#pragma once

#include <QString>
#include <QVector>

namespace bath {

struct ExampleRoutine {
  QString path;   // absolute file path
  QString title;  // translated title; the file's base name for a file this version has no title for
};

// The folder searched: examplesDir() = dataDir()/examples (devices/data_dir.h).
QString examplesDir();
// Every *.bathroutine in examplesDir(), ordered by title; empty when the folder is missing.
QVector<ExampleRoutine> installedExamples();
// The translated title of the example file named `file_name` (e.g. "back-waves.bathroutine"); empty when
// this version does not know it.
QString exampleTitle(const QString& file_name);

}  // namespace bath
