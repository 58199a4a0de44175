// The devices' names for people, in the chosen language. Devices describe themselves in English (logs,
// the command line, recorded sessions); the GUI names the ones it knows by their spec instead.
#pragma once

#include <QCoreApplication>
#include <QString>

#include <string>

namespace bath {

class DeviceNames {
  Q_DECLARE_TR_FUNCTIONS(bath::DeviceNames)

 public:
  // The camera in the status bar: `spec` as opened (sim:back, seq:DIR, …), `description` its own words.
  static QString camera(const std::string& spec, const std::string& description);
  // A camera choice in the Devices menu: `spec` as cameraSpecs() lists it, `summary` its English help.
  static QString cameraChoice(const std::string& spec, const std::string& summary);
  // The arm in the status bar.
  static QString arm(const std::string& spec, const std::string& description);
};

}  // namespace bath
