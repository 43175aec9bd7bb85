// write_player: the song decoded once (its samples give the bars and the embedded Vorbis),
// each dance as its .glb, three.js as an import map, all poured into the page template
// data/player/page.html with its script data/player/app.js (core::resource_path).
#include "dancenet/export/player.hpp"

#include "base64.hpp"
#include "three_modules.hpp"

#include "dancenet/audio/bars.hpp"
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/encode.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/audio/io.hpp"
#include "dancenet/core/atomic_file.hpp"
#include "dancenet/core/resources.hpp"
#include "dancenet/core/text.hpp"
#include "dancenet/export/gltf.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace dancenet::exporter {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
  throw std::runtime_error("cannot write '" + path + "': " + problem);
}

std::string read_resource(const std::string& relative, const std::string& path) {
  const std::string file = core::resource_path(relative);
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(path, "the player's " + file + " is missing");
  return {std::istreambuf_iterator<char>(in), {}};
}

// Replaces the first `{{key}}` at or after `from` in `page` by `value`; returns the offset
// just past it, where the next key is looked for (so a value holding "{{...}}" is left alone).
size_t fill(std::string& page, size_t from, const std::string& key, const std::string& value, const std::string& path) {
  const std::string mark = "{{" + key + "}}";
  const size_t at = page.find(mark, from);
  if (at == std::string::npos) fail(path, "the player template lacks " + mark);
  page.replace(at, mark.size(), value);
  return at + value.size();
}

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

// JSON that may sit inside a <script> element: "</" (as in "</script>") cannot end it early.
std::string script_safe(std::string json) {
  for (size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3)) json.insert(at + 1, "\\");
  return json;
}

constexpr const char* kPage = "data/player/page.html";
constexpr const char* kApp = "data/player/app.js";

}  // namespace

void check_player(const std::string& path) {
  if (core::lower_extension(path) != ".html") fail(path, "a web player's file name ends in .html");
  three_root(path);
  for (const char* file : {kPage, kApp})
    if (!fs::exists(core::resource_path(file))) fail(path, "the player's " + core::resource_path(file) + " is missing");
}

void write_player(const std::string& path, const std::vector<PlayerDancer>& dancers, const PlayerOptions& options) {
  check_player(path);
  if (dancers.empty()) fail(path, "no dance to play");
  for (const PlayerDancer& d : dancers)
    if (!d.motion) fail(path, "dancer '" + d.label + "' has no motion");
  if (options.music.empty()) fail(path, "the web player needs the song (the music file the dance is for)");
  // three.js first: a missing install is found before the song is decoded.
  const std::string imports = import_map(three_modules(
      {"build/three.module.js", "examples/jsm/loaders/GLTFLoader.js", "examples/jsm/controls/OrbitControls.js"}, path));
  std::string page = read_resource(kPage, path);
  const std::string app = read_resource(kApp, path);

  const audio::Audio song = audio::load_audio(options.music, audio::kSampleRate);
  const audio::Analysis analysis = audio::analyze(song.samples);
  std::vector<double> beats = dancers[0].motion->beats;
  if (beats.empty()) beats = audio::track_beats(analysis).beats;
  audio::BarOptions bar_options;
  bar_options.model = options.bar_model;
  const audio::BarTrack bars = audio::track_bars(analysis, beats, bar_options);

  nlohmann::json data;
  data["title"] = fs::path(options.music).filename().string();
  data["song_seconds"] = song.duration();
  data["beats"] = beats;
  data["downbeats"] = bars.downbeats;
  data["beats_per_bar"] = bars.beats_per_bar;
  data["phrase_starts"] = bars.phrase_starts;
  data["beat_in_phrase"] = bars.beat_in_phrase;  // the page counts them: "1 2 3 4 5 6 7 8"
  data["dancers"] = nlohmann::json::array();
  for (const PlayerDancer& d : dancers) {
    GltfOptions gltf;
    gltf.song = data["title"];
    std::string glb;
    try {
      glb = glb_bytes(*d.motion, gltf, path);  // checks the motion (frames, finite values, unit rotations)
    } catch (const std::exception& e) {
      fail(path, "dance '" + d.label + "': " + e.what());
    }
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // the mean pelvis position: the page centres the dance on it
    for (const Eigen::Vector3f& r : d.motion->root_positions) centre += r.cast<double>() / double(d.motion->frames());
    data["dancers"].push_back({{"label", d.label}, {"centre", {centre.x(), centre.z()}}, {"glb", base64(glb)}});
  }
  data["audio"] = base64(audio::encode_ogg_vorbis(options.music, song.samples, song.sample_rate, options.vorbis_quality));

  // In the template's order: title, import map, data, script.
  size_t at = fill(page, 0, "TITLE", html_escape(data["title"]), path);
  at = fill(page, at, "IMPORTMAP", script_safe(imports), path);
  at = fill(page, at, "DATA", script_safe(data.dump()), path);
  fill(page, at, "APP", app, path);
  core::write_file_atomically(path, page);
}

}  // namespace dancenet::exporter
