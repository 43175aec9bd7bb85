// Binary FBX node records: encoding and bounds-checked decoding (fbx_binary.hpp).
#include "dancenet/export/fbx_binary.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace dancenet::exporter::fbx {
namespace {

constexpr char kMagic[] = "Kaydara FBX Binary  \0\x1a\0";  // 23 bytes, the array's own NUL excluded
constexpr size_t kMagicSize = 23;
// The footer's fixed bytes, as Blender's writer and the FBX SDK end a file.
constexpr unsigned char kFooterId[16] = {0xfa, 0xbc, 0xab, 0x09, 0xd0, 0xc8, 0xd4, 0x66,
                                         0xb1, 0x76, 0xfb, 0x83, 0x1c, 0xf7, 0x26, 0x7e};
constexpr unsigned char kFooterMagic[16] = {0xf8, 0x5a, 0x8c, 0x6a, 0xde, 0xf5, 0xd9, 0x7e,
                                            0xec, 0xe9, 0x0c, 0xe3, 0x75, 0x8f, 0x29, 0x0b};

bool wide(std::uint32_t version) { return version >= 7500; }

template <typename T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));  // little-endian hosts only (x86-64, arm64)
  out.append(b, sizeof(T));
}

template <typename T>
void put_array(std::string& out, char type, const std::vector<T>& values) {
  out += type;
  const size_t bytes = values.size() * sizeof(T);
  std::string data(reinterpret_cast<const char*>(values.data()), bytes);
  std::uint32_t encoding = 0;
  if (bytes > 128) {
    uLongf size = compressBound(bytes);
    std::string packed(size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(packed.data()), &size, reinterpret_cast<const Bytef*>(data.data()), bytes,
                  Z_DEFAULT_COMPRESSION) != Z_OK)
      throw std::runtime_error("FBX encoding: zlib failed to compress an array");
    packed.resize(size);
    data = std::move(packed);
    encoding = 1;
  }
  put<std::uint32_t>(out, std::uint32_t(values.size()));
  put<std::uint32_t>(out, encoding);
  put<std::uint32_t>(out, std::uint32_t(data.size()));
  out += data;
}

void put_property(std::string& out, const Property& p) {
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          out += 'C';
          out += char(v ? 1 : 0);
        } else if constexpr (std::is_same_v<T, std::int16_t>) {
          out += 'Y', put(out, v);
        } else if constexpr (std::is_same_v<T, std::int32_t>) {
          out += 'I', put(out, v);
        } else if constexpr (std::is_same_v<T, std::int64_t>) {
          out += 'L', put(out, v);
        } else if constexpr (std::is_same_v<T, float>) {
          out += 'F', put(out, v);
        } else if constexpr (std::is_same_v<T, double>) {
          out += 'D', put(out, v);
        } else if constexpr (std::is_same_v<T, std::string>) {
          out += 'S', put<std::uint32_t>(out, std::uint32_t(v.size())), out += v;
        } else if constexpr (std::is_same_v<T, Raw>) {
          out += 'R', put<std::uint32_t>(out, std::uint32_t(v.bytes.size())), out += v.bytes;
        } else if constexpr (std::is_same_v<T, BoolArray>) {
          put_array(out, 'b', v.values);
        } else if constexpr (std::is_same_v<T, std::vector<std::int32_t>>) {
          put_array(out, 'i', v);
        } else if constexpr (std::is_same_v<T, std::vector<std::int64_t>>) {
          put_array(out, 'l', v);
        } else if constexpr (std::is_same_v<T, std::vector<float>>) {
          put_array(out, 'f', v);
        } else {
          put_array(out, 'd', v);
        }
      },
      p);
}

// Blender's writer (and so, by its account, the SDK) closes these with a null record even
// when they have no children.
bool always_closed(const std::string& name) { return name == "AnimationStack" || name == "AnimationLayer"; }

void put_node(std::string& out, const Node& n, std::uint32_t version) {
  if (n.name.empty() || n.name.size() > 255) throw std::runtime_error("FBX encoding: a node name must be 1-255 bytes");
  const size_t start = out.size(), word = wide(version) ? 8 : 4;
  out.append(3 * word, '\0');  // end offset, property count, property bytes: patched below
  out += char(n.name.size());
  out += n.name;
  const size_t props_start = out.size();
  for (const Property& p : n.properties) put_property(out, p);
  const size_t props_bytes = out.size() - props_start;
  for (const Node& c : n.children) put_node(out, c, version);
  if (!n.children.empty() || n.properties.empty() || always_closed(n.name)) out.append(3 * word + 1, '\0');
  auto patch = [&](size_t at, std::uint64_t v) {
    if (word == 8) {
      std::memcpy(out.data() + at, &v, 8);
    } else {
      if (v > 0xffffffffu) throw std::runtime_error("FBX encoding: file over 4 GiB needs version 7500");
      const std::uint32_t w = std::uint32_t(v);
      std::memcpy(out.data() + at, &w, 4);
    }
  };
  patch(start, out.size());
  patch(start + word, n.properties.size());
  patch(start + 2 * word, props_bytes);
}

// ---- decoding --------------------------------------------------------------------------

class Reader {
 public:
  Reader(const std::string& bytes, const std::string& what) : b_(bytes), what_(what) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw std::runtime_error(what_ + ": not a readable binary FBX file (" + problem + ")");
  }

  Document document() {
    if (b_.size() < kMagicSize + 4 || b_.compare(0, kMagicSize, kMagic, kMagicSize) != 0)
      fail("no 'Kaydara FBX Binary' header");
    pos_ = kMagicSize;
    Document d;
    d.version = get<std::uint32_t>();
    if (d.version < 7100 || d.version > 7700) fail("version " + std::to_string(d.version) + " is not 7100-7700");
    word_ = wide(d.version) ? 8 : 4;
    // Top-level records until a null record or too little room for one (the footer follows).
    while (b_.size() - pos_ >= 3 * word_ + 1) {
      Node n;
      if (!node(n, b_.size(), 0)) break;
      d.root.children.push_back(std::move(n));
    }
    if (d.root.children.empty()) fail("no node records");
    return d;
  }

 private:
  template <typename T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }

  void need(size_t n) const {
    if (n > b_.size() - pos_) fail("truncated at byte " + std::to_string(pos_));
  }

  std::uint64_t offset() { return word_ == 8 ? get<std::uint64_t>() : get<std::uint32_t>(); }

  // One record ending no later than `limit`; false for a null record.
  bool node(Node& n, size_t limit, int depth) {
    if (depth > 64) fail("more than 64 levels of nesting");
    const size_t start = pos_;
    const std::uint64_t end = offset(), count = offset(), props_bytes = offset();
    const std::uint8_t name_len = get<std::uint8_t>();
    if (end == 0 && count == 0 && props_bytes == 0 && name_len == 0) return false;
    if (end <= start || end > limit) fail("record at byte " + std::to_string(start) + " ends outside its parent");
    need(name_len);
    n.name.assign(b_.data() + pos_, name_len);
    pos_ += name_len;
    const size_t props_start = pos_;
    if (props_start > end || props_bytes > end - props_start) fail("properties of '" + n.name + "' overrun the record");
    if (count > props_bytes) fail("'" + n.name + "' claims more properties than bytes");
    for (std::uint64_t i = 0; i < count; ++i) n.properties.push_back(property(props_start + props_bytes));
    if (pos_ != props_start + props_bytes) fail("'" + n.name + "' property bytes disagree with its properties");
    while (pos_ < end) {
      Node c;
      if (!node(c, end, depth + 1)) break;
      n.children.push_back(std::move(c));
    }
    if (pos_ != end) fail("'" + n.name + "' children do not end at its end offset");
    return true;
  }

  Property property(size_t limit) {
    need(1);
    const char type = b_[pos_++];
    switch (type) {
      case 'C': return get<std::uint8_t>() != 0;
      case 'Y': return get<std::int16_t>();
      case 'I': return get<std::int32_t>();
      case 'L': return get<std::int64_t>();
      case 'F': return get<float>();
      case 'D': return get<double>();
      case 'S': return std::string(bytes(limit));
      case 'R': return Raw{bytes(limit)};
      case 'b': return BoolArray{array<std::uint8_t>(limit)};
      case 'i': return array<std::int32_t>(limit);
      case 'l': return array<std::int64_t>(limit);
      case 'f': return array<float>(limit);
      case 'd': return array<double>(limit);
      default: fail("unknown property type " + std::to_string(int(static_cast<unsigned char>(type))));
    }
  }

  std::string bytes(size_t limit) {
    const std::uint32_t n = get<std::uint32_t>();
    if (n > limit - std::min(limit, pos_)) fail("string past its record");
    std::string s(b_.data() + pos_, n);
    pos_ += n;
    return s;
  }

  template <typename T>
  std::vector<T> array(size_t limit) {
    const std::uint32_t count = get<std::uint32_t>(), encoding = get<std::uint32_t>(), stored = get<std::uint32_t>();
    if (stored > limit - std::min(limit, pos_)) fail("array past its record");
    const std::uint64_t size = std::uint64_t(count) * sizeof(T);
    if (size > (std::uint64_t(1) << 31)) fail("array of " + std::to_string(count) + " elements");
    std::vector<T> out(count);
    if (encoding == 0) {
      if (stored != size) fail("raw array of " + std::to_string(count) + " elements in " + std::to_string(stored) + " bytes");
      if (size) std::memcpy(out.data(), b_.data() + pos_, size);  // (an empty vector's data() may be null)
    } else if (encoding == 1 && size == 0) {
      // An empty array, compressed: nothing to inflate into.
    } else if (encoding == 1) {
      // zlib cannot expand by more than ~1032:1, so a small stream claiming a huge array is refused
      // before the allocation matters.
      if (size > std::uint64_t(stored) * 1100 + 64) fail("compressed array too small for its count");
      uLongf got = uLongf(size);
      if (uncompress(reinterpret_cast<Bytef*>(out.data()), &got, reinterpret_cast<const Bytef*>(b_.data() + pos_),
                     stored) != Z_OK ||
          got != size)
        fail("compressed array does not inflate to its count");
    } else {
      fail("array encoding " + std::to_string(encoding));
    }
    pos_ += stored;
    return out;
  }

  const std::string& b_;
  const std::string& what_;
  size_t pos_ = 0, word_ = 4;
};

}  // namespace

Node& Node::add(const std::string& child) {
  children.push_back(Node{child, {}, {}});
  return children.back();
}

const Node* Node::find(const std::string& child) const {
  for (const Node& c : children)
    if (c.name == child) return &c;
  return nullptr;
}

std::string encode(const Node& root, std::uint32_t version) {
  std::string out(kMagic, kMagicSize);
  put<std::uint32_t>(out, version);
  for (const Node& n : root.children) put_node(out, n, version);
  out.append(wide(version) ? 25 : 13, '\0');  // closes the top-level list
  out.append(reinterpret_cast<const char*>(kFooterId), 16);
  out.append(4, '\0');
  const size_t pad = 16 - out.size() % 16;  // to a 16-byte boundary, at least 1 byte
  out.append(pad, '\0');
  put<std::uint32_t>(out, version);
  out.append(120, '\0');
  out.append(reinterpret_cast<const char*>(kFooterMagic), 16);
  return out;
}

Document decode(const std::string& bytes, const std::string& what) { return Reader(bytes, what).document(); }

}  // namespace dancenet::exporter::fbx
