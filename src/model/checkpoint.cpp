// Checkpoint save/load over core's safetensors I/O.
#include "dancenet/model/checkpoint.hpp"

#include "dancenet/core/safetensors.hpp"

#include <cmath>
#include <stdexcept>

namespace dancenet::model {
namespace {

void check_finite(const std::vector<float>& v, const std::string& what) {
  for (float x : v)
    if (!std::isfinite(x)) throw std::runtime_error(what + " holds NaN or Inf");
}

// The normalisation tensors of a stage: "sK.norm.output.{mean,std}" and, for stage 2,
// "sK.norm.key.{mean,std}". A file without them (the reference's, older models) keeps the
// identity normalisation.
template <class Model>  // StageModel or const StageModel
auto norm_entries(Model& m) {
  const std::string p = "s" + std::to_string(m.stage()) + ".norm.";
  std::vector<std::pair<std::string, decltype(&m.norm.output)>> e{{p + "output", &m.norm.output}};
  if (m.stage() == 2) e.emplace_back(p + "key", &m.norm.key);
  return e;
}

void load_norm(StageModel& m, const std::map<std::string, Tensor>& tensors, const std::string& path) {
  for (auto& [name, cn] : norm_entries(m)) {
    auto mean = tensors.find(name + ".mean"), sd = tensors.find(name + ".std");
    if (mean == tensors.end() && sd == tensors.end()) continue;
    if (mean == tensors.end() || sd == tensors.end() || mean->second.numel() != cn->channels() ||
        sd->second.numel() != cn->channels())
      throw std::runtime_error(path + ": " + name + " needs a mean and a std of " + std::to_string(cn->channels()) +
                               " values");
    ChannelNorm n{std::vector<float>(mean->second.data(), mean->second.data() + cn->channels()),
                  std::vector<float>(sd->second.data(), sd->second.data() + cn->channels())};
    check_finite(n.mean, path + ": " + name + ".mean");
    check_finite(n.std, path + ": " + name + ".std");
    for (float v : n.std)
      if (v < 0) throw std::runtime_error(path + ": " + name + ".std holds a negative spread");
    *cn = std::move(n);
  }
}

}  // namespace

const StageModel& Checkpoint::stage(int s) const {
  const StageModel* m = s == 1 ? stage1.get() : s == 2 ? stage2.get() : nullptr;
  if (!m) throw std::runtime_error("checkpoint has no stage " + std::to_string(s));
  return *m;
}

void save_checkpoint(const std::string& path, const std::vector<const StageModel*>& stages,
                     const std::map<int, FeatureStats>& feature_stats,
                     const std::map<std::string, std::string>& extra_metadata) {
  if (stages.empty()) throw std::runtime_error(path + ": no stage to save");
  std::map<std::string, Tensor> tensors;
  nlohmann::json present = nlohmann::json::array();
  for (const StageModel* m : stages) {
    if (m->config().json != stages.front()->config().json)
      throw std::runtime_error(path + ": stages with different configs cannot share a checkpoint");
    present.push_back(m->stage());
    for (const core::ParameterStore* ps : {&m->generator_params, &m->discriminator_params})
      for (const auto& [name, t] : ps->items()) tensors[name] = t.detach();
    for (auto& [name, cn] : norm_entries(*m)) {
      if (cn->is_identity()) continue;
      tensors[name + ".mean"] = Tensor::from_vector(cn->mean, {cn->channels()});
      tensors[name + ".std"] = Tensor::from_vector(cn->std, {cn->channels()});
    }
  }
  nlohmann::json stats = nlohmann::json::object();
  for (const auto& [stage, st] : feature_stats) {
    const int want = stages.front()->config().dims(stage).in_dim;
    if (int(st.mean.size()) != want || int(st.stddev.size()) != want)
      throw std::runtime_error(path + ": stage " + std::to_string(stage) + " feature statistics must have " +
                               std::to_string(want) + " values each");
    check_finite(st.mean, path + ": stage " + std::to_string(stage) + " feature mean");
    check_finite(st.stddev, path + ": stage " + std::to_string(stage) + " feature std");
    stats[std::to_string(stage)] = {{"mean", st.mean}, {"std", st.stddev}};
  }
  std::map<std::string, std::string> meta = extra_metadata;
  meta["config"] = stages.front()->config().json.dump();
  meta["stages"] = present.dump();
  if (stages.size() == 1) meta["stage"] = std::to_string(stages.front()->stage());
  meta["feature_stats"] = stats.dump();
  meta["format"] = kCheckpointFormat;
  core::write_safetensors(path, tensors, meta);
}

Checkpoint load_checkpoint(const std::string& path) {
  core::SafeTensors file = core::read_safetensors(path);
  Checkpoint ck;
  ck.metadata = file.metadata;
  auto meta = [&](const char* key) -> const std::string* {
    auto it = file.metadata.find(key);
    return it == file.metadata.end() ? nullptr : &it->second;
  };
  if (!meta("config")) throw std::runtime_error(path + ": not a dancenet checkpoint (no config in __metadata__)");
  nlohmann::json cfg_json, stages, stats = nlohmann::json::object();
  try {
    cfg_json = nlohmann::json::parse(*meta("config"));
    stages = meta("stages") ? nlohmann::json::parse(*meta("stages"))
             : meta("stage") ? nlohmann::json::array({std::stoi(*meta("stage"))})
                             : nlohmann::json();
    if (meta("feature_stats")) stats = nlohmann::json::parse(*meta("feature_stats"));
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": corrupt checkpoint metadata (" + e.what() + ")");
  }
  if (!stages.is_array() || stages.empty()) throw std::runtime_error(path + ": checkpoint names no stage");
  const ModelConfig cfg = ModelConfig::from_json(cfg_json, path);
  ck.has_discriminator = true;
  for (const auto& s : stages) {
    if (!s.is_number_integer() || (s.get<int>() != 1 && s.get<int>() != 2))
      throw std::runtime_error(path + ": stage " + s.dump() + " is not 1 or 2");
    auto m = std::make_unique<StageModel>(cfg, s.get<int>());
    try {
      m->generator_params.load(file.tensors, false);
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": " + e.what());
    }
    for (const auto& [name, t] : m->generator_params.items())
      for (int64_t i = 0; i < t.numel(); ++i)
        if (!std::isfinite(t.data()[i])) throw std::runtime_error(path + ": parameter " + name + " holds NaN or Inf");
    bool all_d = true;
    for (const auto& [name, t] : m->discriminator_params.items()) all_d &= file.tensors.count(name) > 0;
    if (all_d) m->discriminator_params.load(file.tensors, false);
    ck.has_discriminator &= all_d;
    load_norm(*m, file.tensors, path);
    (s.get<int>() == 1 ? ck.stage1 : ck.stage2) = std::move(m);
  }
  if (!stats.is_object()) throw std::runtime_error(path + ": feature_stats is not an object");
  for (const auto& [key, v] : stats.items()) {
    FeatureStats fs;
    try {
      const int stage = std::stoi(key);
      fs.mean = v.at("mean").get<std::vector<float>>();
      fs.stddev = v.at("std").get<std::vector<float>>();
      if (int(fs.mean.size()) != cfg.dims(stage).in_dim || fs.stddev.size() != fs.mean.size())
        throw std::runtime_error("wrong width");
      check_finite(fs.mean, "mean");
      check_finite(fs.stddev, "std");
      ck.feature_stats[stage] = fs;
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": bad feature statistics for stage " + key + " (" + e.what() + ")");
    }
  }
  return ck;
}

}  // namespace dancenet::model
