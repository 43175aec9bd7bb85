// Parsing and validation of model configs.
#include "dancenet/model/config.hpp"

#include "dancenet/core/json_file.hpp"

#include <cmath>
#include <stdexcept>

namespace dancenet::model {
namespace {

struct Reader {
  const std::string& source;
  const nlohmann::json& at(const nlohmann::json& j, const char* key, const std::string& path) const {
    if (!j.is_object() || !j.contains(key))
      throw std::runtime_error(source + ": missing key '" + path + key + "'");
    return j.at(key);
  }
  int positive_int(const nlohmann::json& j, const char* key, const std::string& path = "") const {
    const auto& v = at(j, key, path);
    if (!v.is_number_integer() || v.get<long>() <= 0 || v.get<long>() > 1'000'000)
      throw std::runtime_error(source + ": '" + path + key + "' must be a positive integer");
    return v.get<int>();
  }
  double number(const nlohmann::json& j, const char* key, const std::string& path = "") const {
    const auto& v = at(j, key, path);
    if (!v.is_number()) throw std::runtime_error(source + ": '" + path + key + "' must be a number");
    return v.get<double>();
  }
  StageDims stage(const nlohmann::json& j, const char* key) const {
    const auto& s = at(j, key, "");
    const std::string p = std::string(key) + ".";
    return {positive_int(s, "in_dim", p), positive_int(s, "dec_in", p), positive_int(s, "out", p)};
  }
};

}  // namespace

ModelConfig ModelConfig::from_json(const nlohmann::json& j, const std::string& source) {
  Reader r{source};
  ModelConfig c;
  c.json = j;
  c.name = j.is_object() && j.contains("name") && j["name"].is_string() ? j["name"].get<std::string>() : "";
  c.joints = r.positive_int(j, "joints");
  const auto& par = r.at(j, "parents", "");
  if (!par.is_array() || int(par.size()) != c.joints)
    throw std::runtime_error(source + ": 'parents' must be an array of 'joints' integers");
  for (const auto& p : par) {
    if (!p.is_number_integer()) throw std::runtime_error(source + ": 'parents' must hold integers");
    c.parents.push_back(p.get<int>());
  }
  c.frame_features = r.positive_int(j, "frame_features");
  c.interval_subwindows = r.positive_int(j, "interval_subwindows");
  const auto& e = r.at(j, "encoder", "");
  c.encoder = {r.positive_int(e, "d_model", "encoder."), r.positive_int(e, "heads", "encoder."),
               r.positive_int(e, "layers", "encoder."), r.positive_int(e, "ffn", "encoder.")};
  if (c.encoder.d_model % c.encoder.heads != 0)
    throw std::runtime_error(source + ": encoder.d_model must be divisible by encoder.heads");
  if (c.encoder.d_model % 2 != 0) throw std::runtime_error(source + ": encoder.d_model must be even");
  const auto& d = r.at(j, "decoder", "");
  c.decoder.groups = r.positive_int(d, "groups", "decoder.");
  c.decoder.joint_dim = r.positive_int(d, "joint_dim", "decoder.");
  c.decoder.half_window = r.positive_int(d, "lla_half_window", "decoder.");
  c.decoder.sigma = r.number(d, "lla_sigma", "decoder.");
  c.decoder.embed_blocks = r.positive_int(d, "embed_blocks", "decoder.");
  c.decoder.ffn_blocks = r.positive_int(d, "ffn_blocks", "decoder.");
  if (c.decoder.half_window > 64) throw std::runtime_error(source + ": decoder.lla_half_window must be at most 64");
  c.stage1 = r.stage(j, "stage1");
  c.stage2 = r.stage(j, "stage2");
  const auto& disc = r.at(j, "discriminator", "");
  c.disc_hidden = r.positive_int(disc, "hidden", "discriminator.");
  if (disc.contains("kind")) {
    const auto& k = disc["kind"];
    if (k == "paper") c.disc_kind = ModelConfig::DiscKind::kPaper;
    else if (k == "motion") c.disc_kind = ModelConfig::DiscKind::kMotion;
    else throw std::runtime_error(source + ": 'discriminator.kind' must be \"paper\" or \"motion\"");
  }
  c.act_slope = float(r.number(j, "act_slope"));
  c.ln_eps = float(r.number(j, "ln_eps"));
  c.lambda_rec = float(r.number(j, "lambda_rec"));
  if (c.act_slope < 0) throw std::runtime_error(source + ": act_slope must be >= 0");
  if (!(c.ln_eps > 0)) throw std::runtime_error(source + ": ln_eps must be > 0");
  if (j.contains("dropout") && r.number(j, "dropout") != 0.0)
    throw std::runtime_error(source + ": dropout > 0 is not supported (every shipped config uses 0)");
  if (j.contains("noise")) {
    const auto& n = r.at(j, "noise", "");
    c.noise.dim = r.positive_int(n, "dim", "noise.");
    if (n.contains("phrase_steps")) c.noise.phrase_steps = r.positive_int(n, "phrase_steps", "noise.");
  }
  const auto& o = r.at(j, "optim", "");
  c.optim.lr = float(r.number(o, "lr", "optim."));
  const auto& betas = r.at(o, "betas", "optim.");
  if (!betas.is_array() || betas.size() != 2 || !betas[0].is_number() || !betas[1].is_number())
    throw std::runtime_error(source + ": optim.betas must be two numbers");
  c.optim.beta1 = betas[0].get<float>();
  c.optim.beta2 = betas[1].get<float>();
  c.optim.eps = float(r.number(o, "eps", "optim."));
  if (o.contains("gamma")) c.optim.gamma = float(r.number(o, "gamma", "optim."));
  if (o.contains("milestones") && o["milestones"].is_array())
    for (const auto& m : o["milestones"]) c.optim.milestones.push_back(m.get<long>());
  if (j.contains("train")) {
    const auto& t = r.at(j, "train", "");
    if (t.contains("adv_warmup_steps")) {
      const auto& w = t["adv_warmup_steps"];
      if (!w.is_number_integer() || w.get<long>() < 0)
        throw std::runtime_error(source + ": 'train.adv_warmup_steps' must be a non-negative integer");
      c.training.adv_warmup_steps = w.get<long>();
    }
    // One number for both stages or [stage 1, stage 2], each in [0, hi].
    const auto per_stage = [&](const char* key, std::array<double, 2>& v, int hi) {
      if (!t.contains(key)) return;
      const auto& w = t[key];
      if (w.is_array() && w.size() == 2 && w[0].is_number() && w[1].is_number())
        v = {w[0].get<double>(), w[1].get<double>()};
      else if (w.is_number())
        v.fill(w.get<double>());
      else
        v.fill(NAN);
      for (double x : v)
        if (!(x >= 0 && x <= hi))
          throw std::runtime_error(source + ": 'train." + key + "' must be in [0, " + std::to_string(hi) +
                                   "], one number or [stage 1, stage 2]");
    };
    per_stage("adv_weight", c.training.adv_weight, 1000);
    per_stage("scheduled_sampling", c.training.scheduled_sampling, 1);
    per_stage("instance_noise", c.training.instance_noise, 10);
    if (t.contains("grad_clip")) c.training.grad_clip = r.number(t, "grad_clip", "train.");
    if (!(c.training.grad_clip >= 0)) throw std::runtime_error(source + ": train.grad_clip must be >= 0");
    if (t.contains("normalise")) {
      if (!t["normalise"].is_boolean()) throw std::runtime_error(source + ": 'train.normalise' must be true or false");
      c.training.normalise = t["normalise"].get<bool>();
    }
    if (t.contains("residual_knots")) {  // true: the straight line, as model files from before the spline say
      const auto& k = t["residual_knots"];
      if (k.is_boolean())
        c.training.residual_knots = k.get<bool>() ? KeyLine::kStraight : KeyLine::kNone;
      else if (k == "none" || k == "straight" || k == "spline")
        c.training.residual_knots = k == "none" ? KeyLine::kNone : k == "straight" ? KeyLine::kStraight : KeyLine::kSpline;
      else
        throw std::runtime_error(source + ": 'train.residual_knots' must be \"none\", \"straight\", \"spline\", true or false");
    }
    if (t.contains("adv_loss")) {
      const auto& l = t["adv_loss"];
      if (!l.is_string() || (l != "bce" && l != "lsgan" && l != "hinge"))
        throw std::runtime_error(source + ": 'train.adv_loss' must be \"bce\", \"lsgan\" or \"hinge\"");
      c.training.adv_loss = l.get<std::string>();
    }
    const auto bounded = [&](const char* key, double& v, int hi) {
      if (!t.contains(key)) return;
      v = r.number(t, key, "train.");
      if (!(v >= 0 && v <= hi))
        throw std::runtime_error(source + ": 'train." + key + "' must be in [0, " + std::to_string(hi) + "]");
    };
    bounded("d_lr_scale", c.training.d_lr_scale, 100);
    bounded("key_noise", c.training.key_noise, 10);
    bounded("diversity", c.training.diversity, 100);
  }
  return c;
}

ModelConfig ModelConfig::load(const std::string& path) {
  return from_json(core::read_json_file(path, "config"), path);
}

const StageDims& ModelConfig::dims(int stage) const {
  if (stage == 1) return stage1;
  if (stage == 2) return stage2;
  throw std::runtime_error("model stage must be 1 or 2, got " + std::to_string(stage));
}

}  // namespace dancenet::model
