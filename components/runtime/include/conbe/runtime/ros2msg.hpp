#pragma once
// ROS 2 message definitions (.msg text, the `ros2msg` schema encoding of Foxglove and rosbag2) from
// the IDL files of idl/, so a type is defined once and tools that know nothing of conbe can decode it.
//
// The IDL subset conbe writes (and rosidl generates): `module pkg { module msg { ... } }`, `@final`
// structs of primitive, string, string<N>, nested (`pkg::msg::T`), fixed-array (`T name[N]`) and
// sequence<T> / sequence<T, N> fields, and constants in a `module T_Constants { const ...; }`.
// Everything else is refused with file:line.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace conbe::rt::ros2msg {

struct Field {
  std::string idl_type;   // as written: "sequence<string<32>, 16>", "conbe_msgs::msg::Blob", "double"
  std::string name;
  long array_length = 0;  // T name[N]: N; otherwise 0
  std::string comment;    // the line's trailing // comment
};

struct Constant {
  std::string idl_type;
  std::string name;
  std::string value;  // as written
};

struct Struct {
  std::string package;  // "conbe_msgs"
  std::string name;     // "Features"
  std::vector<Constant> constants;
  std::vector<Field> fields;

  [[nodiscard]] std::string ros_name() const { return package + "/msg/" + name; }      // conbe_msgs/msg/Features
  [[nodiscard]] std::string dds_name() const { return package + "::msg::dds_::" + name + "_"; }
};

class IdlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The structs of one IDL file, in order. `file` names it in errors ("file:line: ...").
[[nodiscard]] std::vector<Struct> parse_idl(const std::string& text, const std::string& file);

/// The .msg body of one struct: constants first (`byte OK=0`), then one line per field
/// (`float64[6] probabilities  # sums to 1`).
[[nodiscard]] std::string msg_text(const Struct& s);

/// Every struct's full ros2msg schema: its own .msg body, then each type it uses (depth first, each
/// once) after a line of 80 '=' and `MSG: pkg/Name`, as rosbag2 writes them. Keyed by ros_name().
/// Throws IdlError when a struct uses a type that none of `structs` defines.
[[nodiscard]] std::map<std::string, std::string> schemas(const std::vector<Struct>& structs);

}  // namespace conbe::rt::ros2msg
