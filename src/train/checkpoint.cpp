// safetensors checkpoints (see checkpoint.hpp).
#include "dancenet/train/checkpoint.hpp"

#include "dancenet/data/atomic_file.hpp"

#include <bit>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace dancenet::train {

using nlohmann::json;

void save_checkpoint(const std::string& path, const Checkpoint& ckpt) {
  static_assert(std::endian::native == std::endian::little);
  json header = json::object();
  json meta = json::object();
  for (auto& [k, v] : ckpt.meta.items()) meta[k] = v.is_string() ? v.get<std::string>() : v.dump();
  meta["format_version"] = std::to_string(kCheckpointVersion);
  header["__metadata__"] = meta;
  size_t offset = 0;
  for (const auto& [name, a] : ckpt.state) {
    int64_t n = 1;
    for (int64_t d : a.shape) n *= d;
    if (n != static_cast<int64_t>(a.values.size()))
      throw std::runtime_error(path + ": state entry " + name + " does not fill its shape");
    header[name] = {{"dtype", "F32"}, {"shape", a.shape}, {"data_offsets", {offset, offset + 4 * a.values.size()}}};
    offset += 4 * a.values.size();
  }
  std::string text = header.dump();
  text.resize((8 + text.size() + 7) / 8 * 8 - 8, ' ');
  const uint64_t n = text.size();
  data::write_file_atomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(&n), 8);
    out.write(text.data(), text.size());
    for (const auto& [name, a] : ckpt.state)
      out.write(reinterpret_cast<const char*>(a.values.data()), 4 * a.values.size());
  });
}

Checkpoint load_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open checkpoint");
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  auto fail = [&](const std::string& what) -> std::runtime_error { return std::runtime_error(path + ": " + what); };
  if (bytes.size() < 8) throw fail("not a checkpoint (file too short)");
  uint64_t n = 0;
  std::memcpy(&n, bytes.data(), 8);
  if (n > bytes.size() - 8) throw fail("truncated or corrupt checkpoint (header length beyond the file)");
  json header;
  try {
    header = json::parse(bytes.begin() + 8, bytes.begin() + 8 + n);
  } catch (const std::exception& e) {
    throw fail(std::string("corrupt checkpoint header: ") + e.what());
  }
  const size_t data_size = bytes.size() - 8 - n;
  const char* data = bytes.data() + 8 + n;
  Checkpoint c;
  try {
    for (auto& [name, e] : header.items()) {
      if (name == "__metadata__") {
        for (auto& [k, v] : e.items()) {
          const std::string s = v.get<std::string>();
          auto parsed = json::parse(s, nullptr, false);
          c.meta[k] = parsed.is_discarded() ? json(s) : parsed;
        }
        continue;
      }
      if (e.at("dtype") != "F32") throw fail("entry " + name + " is not F32");
      NamedArray a;
      a.shape = e.at("shape").get<std::vector<int64_t>>();
      const auto off = e.at("data_offsets").get<std::vector<uint64_t>>();
      uint64_t count = 1;
      for (int64_t d : a.shape) {
        if (d < 0 || d > (int64_t(1) << 40)) throw fail("entry " + name + " has an absurd shape");
        count *= uint64_t(d);
      }
      if (off.size() != 2 || off[0] > off[1] || off[1] > data_size || off[1] - off[0] != 4 * count)
        throw fail("entry " + name + " lies outside the file (truncated?)");
      a.values.resize(count);
      std::memcpy(a.values.data(), data + off[0], 4 * count);
      c.state[name] = std::move(a);
    }
  } catch (const json::exception& e) {
    throw fail(std::string("corrupt checkpoint header: ") + e.what());
  }
  if (c.meta.value("format_version", 0) != kCheckpointVersion)
    throw fail("checkpoint format version is not " + std::to_string(kCheckpointVersion));
  return c;
}

}  // namespace dancenet::train
