// Beat times from a text or JSON file, checked; folders of songs with known bars (beats_file.hpp).
#include "dancenet/audio/beats_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "dancenet/audio/constants.hpp"
#include "dancenet/core/json_file.hpp"

namespace dancenet::audio {
namespace {

// `what` names a time in the messages; `need` says that fewer than 2 will not do.
void check_times(const std::string& path, const std::vector<double>& beats, const std::string& what = "beat",
                 const std::string& need = "at least 2 are needed") {
  for (size_t i = 0; i < beats.size(); ++i) {
    const double t = beats[i];
    const std::string where = path + ": " + what + " " + std::to_string(i + 1) + " (" + std::to_string(t) + " s)";
    if (!std::isfinite(t) || t < 0) throw std::runtime_error(where + " is not a time (negative or not finite)");
    if (t > kMaxDurationSeconds) throw std::runtime_error(where + " is past audio's 3-hour limit");
    if (i > 0 && !(t > beats[i - 1])) throw std::runtime_error(where + " is not after the " + what + " before it");
  }
  if (beats.size() < 2)
    throw std::runtime_error(path + ": " + std::to_string(beats.size()) + " " + what + "(s); " + need);
}

// The array `key` of an object, or the whole of a bare array; `what` names one of its times.
std::vector<double> from_json(const std::string& path, const nlohmann::json& j, const std::string& key = "beats",
                              const std::string& what = "beat") {
  const nlohmann::json* list = &j;
  if (j.is_object()) {
    if (!j.contains(key)) throw std::runtime_error(path + ": JSON object without a \"" + key + "\" array");
    list = &j[key];
  }
  if (!list->is_array()) throw std::runtime_error(path + ": \"" + key + "\" is not an array of times");
  if (list->size() > kMaxBeatsInFile)
    throw std::runtime_error(path + ": " + std::to_string(list->size()) + " " + what + "s, more than the limit of " +
                             std::to_string(kMaxBeatsInFile));
  std::vector<double> beats;
  for (size_t i = 0; i < list->size(); ++i) {
    if (!(*list)[i].is_number())
      throw std::runtime_error(path + ": " + what + " " + std::to_string(i + 1) + " is not a number");
    beats.push_back((*list)[i].get<double>());
  }
  return beats;
}

std::vector<double> from_text(const std::string& path, std::istream& in) {
  std::vector<double> beats;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ss(line.substr(first));
    double t;
    std::string rest;
    if (!(ss >> t) || (ss >> rest && rest[0] != '#'))
      throw std::runtime_error(path + ": line " + std::to_string(number) + " is not a time in seconds: \"" +
                               line.substr(0, 40) + "\"");
    if (beats.size() == kMaxBeatsInFile)
      throw std::runtime_error(path + ": more beats than the limit of " + std::to_string(kMaxBeatsInFile));
    beats.push_back(t);
  }
  return beats;
}

}  // namespace

std::vector<double> read_beats_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open beats file");
  char c = 0;
  while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {}
  if (!in) throw std::runtime_error(path + ": empty file");
  std::vector<double> beats;
  if (c == '{' || c == '[') {
    beats = from_json(path, core::read_json_file(path, "beats file"));
  } else {
    in.seekg(0);
    beats = from_text(path, in);
  }
  check_times(path, beats);
  return beats;
}

KnownBars read_known_bars(const std::string& path) {
  const nlohmann::json j = core::read_json_file(path, "beats file");
  if (!j.is_object()) throw std::runtime_error(path + ": not a JSON object with \"beats\" and \"downbeats\"");
  KnownBars bars{from_json(path, j), from_json(path, j, "downbeats", "downbeat")};
  check_times(path, bars.beats);
  check_times(path, bars.downbeats, "downbeat", "bars need at least 2");
  return bars;
}

std::vector<KnownSong> find_known_songs(const std::string& folder) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(folder)) throw std::runtime_error(folder + ": no such folder");
  std::vector<KnownSong> songs;
  const fs::path index = fs::path(folder) / "index.json";
  if (fs::exists(index)) {
    const nlohmann::json j = core::read_json_file(index.string(), "dataset index");
    if (!j.is_object() || !j.contains("items") || !j["items"].is_array())
      throw std::runtime_error(index.string() + ": no \"items\" list");
    for (const auto& item : j["items"]) {
      if (!item.is_object() || !item.contains("music") || !item.contains("beats") || !item["music"].is_string() ||
          !item["beats"].is_string())
        throw std::runtime_error(index.string() + ": an item without \"music\" and \"beats\" paths");
      const std::string music = item["music"];
      songs.push_back({fs::path(music).stem().string(), (fs::path(folder) / music).string(),
                       (fs::path(folder) / item["beats"].get<std::string>()).string()});
    }
  } else {
    std::vector<fs::path> truths;
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".json") truths.push_back(e.path());
    std::sort(truths.begin(), truths.end());
    for (const fs::path& t : truths)
      for (const char* ext : {".wav", ".flac", ".ogg", ".mp3"}) {
        fs::path music = t;
        if (fs::exists(music.replace_extension(ext))) {
          songs.push_back({t.stem().string(), music.string(), t.string()});
          break;
        }
      }
  }
  if (songs.empty()) throw std::runtime_error(folder + ": no songs (index.json, or NAME.json beside NAME.wav)");
  return songs;
}

BeatTrack beat_track_from_times(const std::vector<double>& beats, double duration_s, const std::string& path) {
  check_times(path, beats);
  if (beats.back() > duration_s)
    throw std::runtime_error(path + ": beat " + std::to_string(beats.size()) + " (" + std::to_string(beats.back()) +
                             " s) is after the end of the song (" + std::to_string(duration_s) + " s)");
  BeatTrack track;
  track.beats = beats;
  for (double t : beats) track.frames.push_back(int(std::lround(t * kFrameRate)));
  std::vector<double> gaps;
  for (size_t i = 1; i < beats.size(); ++i) gaps.push_back(beats[i] - beats[i - 1]);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  track.tempo_bpm = 60.0 / gaps[gaps.size() / 2];
  track.confidence = 1.0;
  return track;
}

}  // namespace dancenet::audio
