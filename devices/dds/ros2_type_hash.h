// RIHS01 type hashes (REP-2016, "ROS 2 Interface Type Description"), which ROS 2 Iron and later
// announce for every endpoint as "typehash=RIHS01_<64 hex>;" in its USER_DATA QoS.
//
// The hash is SHA-256 over a JSON text of the type description: the type's name and fields and,
// sorted by name, every type it refers to (transitively), with field default values left out.
// The JSON is written the way Python's json.dumps writes it with separators ", " and ": ", keys in
// the order type_name/fields, name/type, type_id/capacity/string_capacity/nested_type_name. Field
// type ids are those of type_description_interfaces/msg/FieldType (docs/devices.md lists them).
// Descriptions of the types bathassist sends and receives are kept here, written from the .msg
// definitions; the tests check the result against hashes that ROS 2 itself publishes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bath {

// Only visualization_msgs/Marker differs between the distributions bathassist knows: Iron
// inserted texture and mesh-file fields. Humble is the layout sent on the wire.
enum class Ros2Layout { Humble, Jazzy };

// The layout of the ROS 2 the lab runs, from the ROS_DISTRO a sourced ROS 2 environment sets:
// foxy, galactic, humble or unset = Humble; iron, jazzy, kilted, rolling and any newer = Jazzy.
Ros2Layout ros2LayoutFor(const char* ros_distro);
Ros2Layout ros2LayoutFromEnvironment();

// The JSON text that is hashed, for a type such as "std_msgs/msg/String"; empty when the type is
// not one of the described ones.
std::string ros2TypeDescriptionJson(const std::string& type_name, Ros2Layout layout = Ros2Layout::Humble);
// "RIHS01_" + 64 lowercase hex digits, or empty for an unknown type.
std::string ros2TypeHash(const std::string& type_name, Ros2Layout layout = Ros2Layout::Humble);
// The USER_DATA text ROS 2 puts on an endpoint: "typehash=RIHS01_...;".
std::string ros2TypeHashUserData(const std::string& type_name, Ros2Layout layout = Ros2Layout::Humble);

// SHA-256 (FIPS 180-4) of a byte string, as 64 lowercase hex digits.
std::string sha256Hex(const std::string& bytes);

}  // namespace bath
