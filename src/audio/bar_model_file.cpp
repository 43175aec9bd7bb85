// Reading and writing bar model files (bar_model_file.hpp).
#include "dancenet/audio/bar_model_file.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "dancenet/audio/io.hpp"
#include "dancenet/core/json_file.hpp"

namespace dancenet::audio {
namespace {

constexpr const char* kFormat = "dancenet-bar-model";
constexpr int kVersion = 1;

bool meter_in_range(long long m) { return m >= 2 && m <= kMaxBeatsPerBar; }

std::string meter_range() { return "2.." + std::to_string(kMaxBeatsPerBar); }

// "finite and within ±1e+06", for the messages.
std::string weight_range() {
  std::ostringstream s;
  s << "finite and within ±" << kMaxBarWeight;
  return s.str();
}

bool weight_ok(double w) { return std::abs(w) <= kMaxBarWeight; }  // false for NaN too

// A row of kNumBarCues numbers from `j`; `where` names it in the message.
template <class Row>
void read_row(const nlohmann::json& j, Row&& row, const std::string& where) {
  if (!j.is_array() || j.size() != size_t(kNumBarCues))
    throw std::runtime_error(where + " is not a list of " + std::to_string(kNumBarCues) + " numbers (one per cue)");
  for (int c = 0; c < kNumBarCues; ++c) {
    if (!j[c].is_number()) throw std::runtime_error(where + ": weight " + std::to_string(c + 1) + " is not a number");
    row(c) = j[c].get<double>();
  }
}

MeterTemplate read_meter(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw std::runtime_error(where + " is not an object");
  for (const char* key : {"beats_per_bar", "bias", "position_weights", "repeat_weights"})
    if (!j.contains(key)) throw std::runtime_error(where + " has no \"" + key + "\"");
  MeterTemplate t;
  // The meter sizes the weights: its range is checked before they are read.
  const nlohmann::json& m = j["beats_per_bar"];
  if (!m.is_number_integer() || !meter_in_range(m.get<long long>()))
    throw std::runtime_error(where + ": beats_per_bar is not a whole number in " + meter_range());
  t.beats_per_bar = m.get<int>();
  if (!j["bias"].is_number()) throw std::runtime_error(where + ": bias is not a number");
  t.bias = j["bias"].get<double>();
  const nlohmann::json& rows = j["position_weights"];
  if (!rows.is_array() || rows.size() != size_t(t.beats_per_bar))
    throw std::runtime_error(where + ": position_weights is not a list of " + std::to_string(t.beats_per_bar) +
                             " rows (one per beat of the bar)");
  t.position_weights.resize(t.beats_per_bar, kNumBarCues);
  for (int k = 0; k < t.beats_per_bar; ++k)
    read_row(rows[k], t.position_weights.row(k), where + ": position_weights row " + std::to_string(k + 1));
  read_row(j["repeat_weights"], t.repeat_weights, where + ": repeat_weights");
  return t;
}

BarModel model_of(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object() || !j.contains("format") || j["format"] != kFormat)
    throw std::runtime_error(path + ": not a bar model (no \"format\": \"" + kFormat + "\")");
  if (!j.contains("version") || j["version"] != kVersion)
    throw std::runtime_error(path + ": bar model version " + (j.contains("version") ? j["version"].dump().substr(0, 20) : "none") +
                             ", this build reads version " + std::to_string(kVersion));
  nlohmann::json cues = nlohmann::json::array();
  for (const char* name : kBarCueNames) cues.push_back(name);
  if (!j.contains("cues") || j["cues"] != cues)
    throw std::runtime_error(path + ": the model's cues are not this build's (" + cues.dump() +
                             "); fit it again with `dancenet fit-bars`");
  if (!j.contains("meters") || !j["meters"].is_array() || j["meters"].empty())
    throw std::runtime_error(path + ": no \"meters\" list");
  // Distinct meters of 2..kMaxBeatsPerBar beats: a longer list repeats one (found below).
  BarModel model;
  for (size_t i = 0; i < j["meters"].size() && i <= size_t(kMaxBeatsPerBar); ++i)
    model.meters.push_back(read_meter(j["meters"][i], path + ": meter " + std::to_string(i + 1)));
  check_bar_model(model, path);
  return model;
}

}  // namespace

void check_bar_model(const BarModel& model, const std::string& where) {
  if (model.meters.empty()) throw std::runtime_error(where + ": no meters");
  std::set<int> seen;
  for (size_t i = 0; i < model.meters.size(); ++i) {
    const MeterTemplate& t = model.meters[i];
    const std::string meter = where + ": meter " + std::to_string(i + 1);
    if (!meter_in_range(t.beats_per_bar))
      throw std::runtime_error(meter + ": beats_per_bar " + std::to_string(t.beats_per_bar) + " is not in " + meter_range());
    if (!seen.insert(t.beats_per_bar).second)
      throw std::runtime_error(meter + " has " + std::to_string(t.beats_per_bar) + " beats per bar, as an earlier one");
    if (t.position_weights.rows() != t.beats_per_bar)
      throw std::runtime_error(meter + ": " + std::to_string(t.position_weights.rows()) + " rows of position weights for " +
                               std::to_string(t.beats_per_bar) + " beats");
    if (!weight_ok(t.bias)) throw std::runtime_error(meter + ": the bias is not " + weight_range());
    for (int k = 0; k < t.beats_per_bar; ++k)
      for (int c = 0; c < kNumBarCues; ++c)
        if (!weight_ok(t.position_weights(k, c)))
          throw std::runtime_error(meter + ": position weight " + std::to_string(c + 1) + " of row " + std::to_string(k + 1) +
                                   " is not " + weight_range());
    for (int c = 0; c < kNumBarCues; ++c)
      if (!weight_ok(t.repeat_weights(c)))
        throw std::runtime_error(meter + ": repeat weight " + std::to_string(c + 1) + " is not " + weight_range());
  }
}

std::string bar_model_text(const BarModel& model) {
  nlohmann::json meters = nlohmann::json::array();
  for (const MeterTemplate& t : model.meters) {
    nlohmann::json rows = nlohmann::json::array();
    for (int k = 0; k < t.position_weights.rows(); ++k)
      rows.push_back(std::vector<double>(t.position_weights.row(k).data(), t.position_weights.row(k).data() + kNumBarCues));
    meters.push_back({{"beats_per_bar", t.beats_per_bar},
                      {"bias", t.bias},
                      {"position_weights", rows},
                      {"repeat_weights", std::vector<double>(t.repeat_weights.data(), t.repeat_weights.data() + kNumBarCues)}});
  }
  nlohmann::json j = {{"format", kFormat}, {"version", kVersion}, {"cues", kBarCueNames}, {"meters", meters}};
  return j.dump(1) + "\n";
}

void write_bar_model(const std::string& path, const BarModel& model) {
  check_bar_model(model, path + ": not written");
  write_text_file(path, bar_model_text(model));
}

BarModel read_bar_model(const std::string& path) { return model_of(core::read_json_file(path, "bar model"), path); }

}  // namespace dancenet::audio
