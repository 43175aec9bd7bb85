// ParameterStore: parameters by dotted name, in registration order.
#include "dancenet/core/parameter_store.hpp"

#include "tensor_impl.hpp"

#include <cstring>
#include <stdexcept>

namespace dancenet::core {

PackedLayout packed_layout(const std::vector<int64_t>& numels) {
  constexpr int64_t kAlign = 16;  // floats: 64 bytes, the alignment of every storage
  auto aligned = [](int64_t n) { return (n + kAlign - 1) / kAlign * kAlign; };
  PackedLayout l;
  for (int64_t n : numels) {
    l.starts.push_back(l.size);
    l.size = aligned(l.size + n);
  }
  return l;
}

PackedLayout packed_layout(const std::vector<std::pair<std::string, Tensor>>& params) {
  std::vector<int64_t> numels;
  for (const auto& [name, t] : params) numels.push_back(t.numel());
  return packed_layout(numels);
}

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
  if (!packed()) {
    for (auto& [name, t] : items_) t.zero_grad();
    return;
  }
  for (size_t i = 0; i < items_.size(); ++i) {
    TensorImpl& p = *items_[i].second.impl();
    if (!p.grad.defined() || p.grad.data() != grad_block_.data() + starts_[i])  // else re-arm the slice's view
      p.grad = grad_slice(i);
    p.grad.impl()->fresh = true;
  }
}

int64_t ParameterStore::packed_size() const { return packed_layout(items_).size; }

void ParameterStore::pack() {
  if (packed()) return;
  const int64_t n = packed_size();
  pack_into(Tensor::empty({n}), Tensor::empty({n}), true);
}

void ParameterStore::pack(std::span<float> values, std::span<float> grads, bool copy_values) {
  if (packed()) return;
  const int64_t n = packed_size();
  if (int64_t(values.size()) != n || int64_t(grads.size()) != n)
    throw std::logic_error("ParameterStore::pack: blocks of " + std::to_string(values.size()) + " and " +
                           std::to_string(grads.size()) + " floats for a packed size of " + std::to_string(n));
  auto over = [](std::span<float> block) {  // a 1-D tensor over memory it does not own
    auto impl = std::make_shared<TensorImpl>();
    impl->shape = {int64_t(block.size())};
    impl->numel = int64_t(block.size());
    impl->storage = std::make_shared<Storage>(block.data(), impl->numel);
    impl->data = block.data();
    return Tensor(std::move(impl));
  };
  pack_into(over(values), over(grads), copy_values);
}

void ParameterStore::require_packable() const {
  for (const auto& [name, t] : items_)
    if (t.impl()->storage.use_count() > 1)
      throw std::logic_error("ParameterStore::pack: parameter '" + name +
                             "' shares its storage with a view; pack before taking views of parameters");
}

std::vector<bool> ParameterStore::with_grads() const {
  std::vector<bool> w;
  for (const auto& [name, t] : items_) w.push_back(t.grad().defined());
  return w;
}

void ParameterStore::add_grads(const std::vector<bool>& which) {
  if (!packed()) throw std::logic_error("ParameterStore::add_grads: the store is not packed");
  for (size_t i = 0; i < items_.size() && i < which.size(); ++i) {
    TensorImpl& p = *items_[i].second.impl();
    if (which[i] && !p.grad.defined()) p.grad = grad_slice(i);
  }
}

Tensor ParameterStore::grad_slice(size_t i) const {
  return Tensor(make_view_impl(*grad_block_.impl(), grad_block_.impl()->data + starts_[i], items_[i].second.shape()));
}

void ParameterStore::pack_into(Tensor values, Tensor grads, bool copy_values) {
  require_packable();
  value_block_ = std::move(values);
  grad_block_ = std::move(grads);
  starts_ = packed_layout(items_).starts;
  std::memset(grad_block_.data(), 0, sizeof(float) * size_t(grad_block_.numel()));  // the gaps stay zero
  for (size_t i = 0; i < items_.size(); ++i) {  // the parameters share the block's storage: handles keep it alive
    TensorImpl& p = *items_[i].second.impl();
    float* at = value_block_.data() + starts_[i];
    if (copy_values) std::memcpy(at, p.data, sizeof(float) * p.numel);
    p.storage = value_block_.impl()->storage;
    p.data = at;
  }
  settle_grads();  // gradients already there move into their slices; the others' slices are zeroed
}

void ParameterStore::settle_grads() {
  if (!packed()) return;
  for (size_t i = 0; i < items_.size(); ++i) {
    TensorImpl& p = *items_[i].second.impl();
    float* slice = grad_block_.data() + starts_[i];
    const size_t bytes = sizeof(float) * p.numel;
    if (!p.grad.defined()) {
      std::memset(slice, 0, bytes);
    } else if (p.grad.data() != slice) {
      std::memcpy(slice, p.grad.data(), bytes);
      p.grad = grad_slice(i);
    } else if (p.grad.impl()->fresh) {  // armed, but no backward reached it
      std::memset(slice, 0, bytes);
      p.grad = Tensor();
    }
  }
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
