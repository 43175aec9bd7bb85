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
