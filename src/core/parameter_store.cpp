// ParameterStore: parameters by dotted name, in registration order.
#include "dancenet/core/parameter_store.hpp"

#include <cstring>
#include <stdexcept>

namespace dancenet::core {

Tensor ParameterStore::add(const std::string& name, Tensor value) {
  if (name.empty()) throw std::invalid_argument("ParameterStore::add: empty parameter name");
  if (index_.count(name)) throw std::invalid_argument("ParameterStore::add: parameter '" + name + "' already exists");
  if (!value.defined()) throw std::invalid_argument("ParameterStore::add: parameter '" + name + "' is undefined");
  if (!value.is_leaf()) value = value.detach();
  value.requires_grad_(true);
  index_[name] = items_.size();
  items_.emplace_back(name, value);
  return value;
}

bool ParameterStore::contains(const std::string& name) const { return index_.count(name) > 0; }

const Tensor& ParameterStore::at(const std::string& name) const {
  auto it = index_.find(name);
  if (it == index_.end()) throw std::out_of_range("parameter '" + name + "' not found");
  return items_[it->second].second;
}

std::vector<Tensor> ParameterStore::tensors() const {
  std::vector<Tensor> v;
  v.reserve(items_.size());
  for (const auto& [name, t] : items_) v.push_back(t);
  return v;
}

int64_t ParameterStore::numel() const {
  int64_t n = 0;
  for (const auto& [name, t] : items_) n += t.numel();
  return n;
}

void ParameterStore::zero_grad() {
  for (auto& [name, t] : items_) t.zero_grad();
}

std::map<std::string, Tensor> ParameterStore::to_map() const {
  std::map<std::string, Tensor> m;
  for (const auto& [name, t] : items_) m.emplace(name, t);
  return m;
}

void ParameterStore::load(const std::map<std::string, Tensor>& values, bool strict) {
  // Check everything first, so a failed load leaves the parameters untouched.
  for (const auto& [name, t] : items_) {
    auto it = values.find(name);
    if (it == values.end()) throw std::runtime_error("parameter '" + name + "' missing from the loaded tensors");
    if (it->second.shape() != t.shape())
      throw std::runtime_error("parameter '" + name + "' has shape " + shape_str(t.shape()) + ", loaded tensor has " +
                               shape_str(it->second.shape()));
  }
  if (strict)
    for (const auto& [name, t] : values)
      if (!index_.count(name)) throw std::runtime_error("loaded tensor '" + name + "' is not a parameter");
  for (auto& [name, t] : items_) std::memcpy(t.data(), values.at(name).data(), sizeof(float) * t.numel());
}

}  // namespace dancenet::core
