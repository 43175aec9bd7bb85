// Checkpoints through core's safetensors reader/writer (see checkpoint.hpp).
#include "dancenet/train/checkpoint.hpp"

#include "dancenet/core/safetensors.hpp"

#include <stdexcept>

namespace dancenet::train {

using nlohmann::json;

void save_checkpoint(const std::string& path, const Checkpoint& ckpt) {
  std::map<std::string, core::Tensor> tensors;
  for (const auto& [name, a] : ckpt.state) {
    int64_t n = 1;
    for (int64_t d : a.shape) n *= d;
    if (n != static_cast<int64_t>(a.values.size()))
      throw std::runtime_error(path + ": state entry " + name + " does not fill its shape");
    tensors[name] = core::Tensor::from_vector(a.values, a.shape);
  }
  std::map<std::string, std::string> meta;
  if (ckpt.meta.is_object())
    for (auto& [k, v] : ckpt.meta.items()) meta[k] = v.is_string() ? v.get<std::string>() : v.dump();
  meta["format_version"] = std::to_string(kCheckpointVersion);
  core::write_safetensors(path, tensors, meta);
}

Checkpoint load_checkpoint(const std::string& path) {
  const core::SafeTensors st = core::read_safetensors(path);
  Checkpoint c;
  for (const auto& [name, t] : st.tensors) {
    NamedArray a;
    a.shape = t.shape();
    a.values.assign(t.data(), t.data() + t.numel());
    c.state[name] = std::move(a);
  }
  c.meta = json::object();
  for (const auto& [k, v] : st.metadata) {
    auto parsed = json::parse(v, nullptr, false);
    c.meta[k] = parsed.is_discarded() ? json(v) : parsed;
  }
  if (c.meta.value("format_version", 0) != kCheckpointVersion)
    throw std::runtime_error(path + ": not a dancenet training checkpoint (format_version " +
                             std::to_string(kCheckpointVersion) + " missing)");
  return c;
}

}  // namespace dancenet::train
