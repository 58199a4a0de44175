#include "engine/body_part.h"

#include <array>

namespace bath {
namespace {

constexpr std::array<const char*, kBodyPartCount> kNames = {
    "none",          "torso",          "head",           "left-upper-arm", "right-upper-arm",
    "left-forearm",  "right-forearm",  "left-hand",      "right-hand",     "left-thigh",
    "right-thigh",   "left-lower-leg", "right-lower-leg", "left-foot",     "right-foot",
};

}  // namespace

const char* bodyPartName(BodyPart part) {
  const auto i = static_cast<std::size_t>(part);
  return i < kNames.size() ? kNames[i] : "none";
}

std::optional<BodyPart> bodyPartFromName(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (name == kNames[i]) return static_cast<BodyPart>(i);
  return std::nullopt;
}

bool isLeftBodyPart(BodyPart part) {
  const int i = static_cast<int>(part);
  return i >= static_cast<int>(BodyPart::LeftUpperArm) && (i - static_cast<int>(BodyPart::LeftUpperArm)) % 2 == 0;
}

BodyPart mirroredBodyPart(BodyPart part) {
  const int i = static_cast<int>(part);
  if (i < static_cast<int>(BodyPart::LeftUpperArm)) return part;
  return static_cast<BodyPart>(isLeftBodyPart(part) ? i + 1 : i - 1);
}

}  // namespace bath
