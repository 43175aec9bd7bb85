// safetensors reader and writer (see safetensors.hpp for the layout and the checks).
#include "dancenet/core/safetensors.hpp"

#include "dancenet/core/atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <bit>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

static_assert(std::endian::native == std::endian::little, "safetensors I/O assumes a little-endian host");

namespace dancenet::core {
namespace {

[[noreturn]] void fail(const std::string& name, const std::string& what) {
  throw std::runtime_error(name + ": " + what);
}

uint64_t read_u64_le(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);
  return v;
}

}  // namespace

SafeTensors parse_safetensors(const uint8_t* bytes, size_t size, const std::string& name) {
  if (size < 8) fail(name, "not a safetensors file (" + std::to_string(size) + " bytes, need at least 8)");
  const uint64_t n = read_u64_le(bytes);
  if (n > kMaxSafetensorsHeader) fail(name, "header length " + std::to_string(n) + " is implausibly large");
  if (n > size - 8)
    fail(name,
         "truncated: header length " + std::to_string(n) + " but only " + std::to_string(size - 8) + " bytes follow");
  const uint8_t* data = bytes + 8 + n;
  const uint64_t data_size = size - 8 - n;

  nlohmann::json header = nlohmann::json::parse(bytes + 8, bytes + 8 + n, nullptr, /*allow_exceptions=*/false);
  if (header.is_discarded()) fail(name, "header is not valid JSON");
  if (!header.is_object()) fail(name, "header is not a JSON object");

  SafeTensors out;
  for (auto& [key, info] : header.items()) {
    if (key == "__metadata__") {
      if (!info.is_object()) fail(name, "__metadata__ is not an object");
      for (auto& [mk, mv] : info.items()) {
        if (!mv.is_string()) fail(name, "__metadata__ value of '" + mk + "' is not a string");
        out.metadata[mk] = mv.get<std::string>();
      }
      continue;
    }
    const std::string where = "tensor '" + key + "'";
    if (!info.is_object()) fail(name, where + ": entry is not an object");
    auto dtype = info.find("dtype");
    if (dtype == info.end() || !dtype->is_string()) fail(name, where + ": missing dtype");
    if (*dtype != "F32") fail(name, where + " has dtype " + dtype->get<std::string>() + ", only F32 is supported");
    auto shape_j = info.find("shape");
    if (shape_j == info.end() || !shape_j->is_array()) fail(name, where + ": missing shape");
    if (shape_j->size() > static_cast<size_t>(kMaxDims))
      fail(name, where + " has " + std::to_string(shape_j->size()) + " dims, at most 4 are supported");
    Shape shape;
    uint64_t numel = 1;
    for (auto& d : *shape_j) {
      if (!d.is_number_unsigned()) fail(name, where + ": shape entries must be non-negative integers");
      const uint64_t v = d.get<uint64_t>();
      if (v > data_size / 4 + 1 || (v && numel > (data_size / 4 + 1) / v))
        fail(name, where + ": shape is larger than the file's data");
      numel *= v;
      shape.push_back(static_cast<int64_t>(v));
    }
    auto offs = info.find("data_offsets");
    if (offs == info.end() || !offs->is_array() || offs->size() != 2 || !(*offs)[0].is_number_unsigned() ||
        !(*offs)[1].is_number_unsigned())
      fail(name, where + ": data_offsets must be two non-negative integers");
    const uint64_t begin = (*offs)[0].get<uint64_t>(), end = (*offs)[1].get<uint64_t>();
    if (begin > end || end > data_size)
      fail(name, where + ": data_offsets [" + std::to_string(begin) + ", " + std::to_string(end) +
                     "] out of range (data is " + std::to_string(data_size) + " bytes)");
    if (end - begin != numel * 4)
      fail(name, where + ": shape " + shape_str(shape) + " needs " + std::to_string(numel * 4) +
                     " bytes, offsets give " + std::to_string(end - begin));
    Tensor t = Tensor::empty(shape);
    if (numel) std::memcpy(t.data(), data + begin, numel * 4);
    out.tensors.emplace(key, std::move(t));
  }
  return out;
}

SafeTensors read_safetensors(const std::string& path) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) fail(path, "cannot open");
  const std::streamoff size = f.tellg();
  if (size < 0) fail(path, "cannot read");
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  f.seekg(0);
  if (size && !f.read(reinterpret_cast<char*>(bytes.data()), size)) fail(path, "read error");
  return parse_safetensors(bytes.data(), bytes.size(), path);
}

void write_safetensors(const std::string& path, const std::map<std::string, Tensor>& tensors,
                       const std::map<std::string, std::string>& metadata) {
  nlohmann::json header = nlohmann::json::object();
  if (!metadata.empty()) header["__metadata__"] = metadata;
  uint64_t offset = 0;
  for (const auto& [name, t] : tensors) {
    if (name == "__metadata__") fail(path, "a tensor cannot be named __metadata__");
    if (!t.defined()) fail(path, "tensor '" + name + "' is undefined");
    const uint64_t bytes = static_cast<uint64_t>(t.numel()) * 4;
    header[name] = {{"dtype", "F32"}, {"shape", t.shape()}, {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
  }
  std::string h = header.dump();
  h.append((8 - h.size() % 8) % 8, ' ');

  write_file_atomically(path, [&](std::ostream& f) {
    const uint64_t n = h.size();
    f.write(reinterpret_cast<const char*>(&n), 8);
    f.write(h.data(), static_cast<std::streamsize>(h.size()));
    for (const auto& [name, t] : tensors)
      f.write(reinterpret_cast<const char*>(t.data()), static_cast<std::streamsize>(t.numel() * 4));
  });
}

}  // namespace dancenet::core
