// Binary FBX as a tree of nodes: encoding (what the FBX writer emits) and decoding (what
// `dancenet info` and the tests read, our files and other producers' such as Blender's).
//
// The container (the format's published facts, as Blender's io_scene_fbx reads and writes
// it): a 27-byte header ("Kaydara FBX Binary  \0", 0x1A, 0x00, uint32 version), then the
// top-level node records, each
//   end offset, property count, property bytes   (uint32 before 7.5, uint64 from 7500 on)
//   uint8 name length, name, the properties, the child records, and a null record (13
//   zero bytes; 25 from 7.5) closing the child list,
// and a footer. A property is one type byte and its value, little-endian:
//   C bool (1 byte)  Y int16  I int32  L int64  F float  D double
//   S string, R raw bytes (uint32 length + bytes)
//   b i l f d arrays of bool/int32/int64/float/double: uint32 count, uint32 encoding
//   (0 raw, 1 zlib), uint32 byte length, the bytes.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace dancenet::exporter::fbx {

struct Raw {  // property type R
  std::string bytes;
  bool operator==(const Raw&) const = default;
};
struct BoolArray {  // property type b: one byte per element
  std::vector<std::uint8_t> values;
  bool operator==(const BoolArray&) const = default;
};

using Property = std::variant<bool, std::int16_t, std::int32_t, std::int64_t, float, double, std::string, Raw,
                              BoolArray, std::vector<std::int32_t>, std::vector<std::int64_t>, std::vector<float>,
                              std::vector<double>>;

struct Node {
  std::string name;
  std::vector<Property> properties;
  std::vector<Node> children;

  // Appends a child named `name` and returns it (a reference valid until the next add).
  Node& add(const std::string& name);
  // The first child called `name`, or null.
  const Node* find(const std::string& name) const;
};

// Our files' version: 7.4, the 32-bit layout every FBX importer reads.
inline constexpr std::uint32_t kVersion = 7400;

// A whole file's bytes: header, `root`'s children as the top-level records, footer.
// Arrays over 128 bytes are zlib-compressed (as the FBX SDK and Blender do).
std::string encode(const Node& root, std::uint32_t version = kVersion);

struct Document {
  std::uint32_t version = 0;
  Node root;  // unnamed; its children are the top-level records
};

// Parses a binary FBX (versions 7100–7700, both offset widths). Throws std::runtime_error
// "`what`: PROBLEM" on anything that is not one: a bad header, offsets past the end or
// inside their own record, truncated properties, unknown property types, arrays whose
// count and bytes disagree or that do not inflate, more than 64 levels of nesting.
Document decode(const std::string& bytes, const std::string& what);

}  // namespace dancenet::exporter::fbx
