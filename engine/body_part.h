// Parts of the body a region preset can name and a simulated scene labels its pixels with. Left and
// right are the person's own: seen from behind (the bath's camera), the person's left arm is on the
// image's left; seen from the front, on its right.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace bath {

enum class BodyPart : std::uint8_t {
  None = 0,  // not the body (wall, stool, floor) or nothing seen
  Torso,
  Head,  // with the neck above the shoulders
  LeftUpperArm,
  RightUpperArm,
  LeftForearm,
  RightForearm,
  LeftHand,
  RightHand,
  LeftThigh,
  RightThigh,
  LeftLowerLeg,
  RightLowerLeg,
  LeftFoot,
  RightFoot,
};
inline constexpr int kBodyPartCount = static_cast<int>(BodyPart::RightFoot) + 1;

// The spelling of the presets and the CLI: "left-upper-arm", "torso", "none", ...
const char* bodyPartName(BodyPart part);
// The inverse of bodyPartName; nullopt for an unknown name.
std::optional<BodyPart> bodyPartFromName(std::string_view name);
// The other side's part (LeftUpperArm <-> RightUpperArm); torso, head and none stay.
BodyPart mirroredBodyPart(BodyPart part);
bool isLeftBodyPart(BodyPart part);

}  // namespace bath
