// Pairing music and motion files per dataset format (see discover.hpp).
#include "dancenet/data/discover.hpp"

#include "dancenet/core/text.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

namespace dancenet::data {

namespace fs = std::filesystem;

Format parse_format(const std::string& name) {
  if (name == "phantomdance") return Format::kPhantomDance;
  if (name == "aistpp") return Format::kAistpp;
  if (name == "bvh") return Format::kBvh;
  if (name == "synth") return Format::kSynth;
  throw std::runtime_error("unknown dataset format '" + name + "' (phantomdance, aistpp, bvh or synth)");
}

const char* format_name(Format f) {
  switch (f) {
    case Format::kPhantomDance: return "phantomdance";
    case Format::kAistpp: return "aistpp";
    case Format::kBvh: return "bvh";
    case Format::kSynth: return "synth";
  }
  return "?";
}

std::string aistpp_music_id(const std::string& sequence_name) {
  size_t begin = 0;
  for (int field = 0; field < 4; ++field) {
    begin = sequence_name.find('_', begin);
    if (begin == std::string::npos) return "";
    ++begin;
  }
  const size_t end = sequence_name.find('_', begin);
  return sequence_name.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
}

namespace {

bool is_audio(const fs::path& p) {
  static const std::set<std::string> ext{".wav", ".flac", ".ogg", ".mp3"};
  return ext.count(core::lower_extension(p.string())) > 0;
}

// Every regular file under root (relative paths, sorted, so results never depend on the
// directory iteration order).
std::vector<fs::path> files_under(const fs::path& root) {
  std::vector<fs::path> out;
  for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied);
       it != fs::recursive_directory_iterator(); ++it)
    if (it->is_regular_file()) out.push_back(fs::relative(it->path(), root));
  std::sort(out.begin(), out.end());
  return out;
}

// Motion files of one extension paired with audio of the same stem (or, for AIST++, of the
// stem `music_key` returns).
Discovery pair_by_stem(const fs::path& root, const std::string& motion_ext,
                       std::string (*music_key)(const std::string&), bool report_unused_audio) {
  const auto files = files_under(root);
  std::map<std::string, std::vector<std::string>> audio;  // stem → files
  for (const auto& f : files)
    if (is_audio(f)) audio[f.stem().string()].push_back(f.string());
  Discovery d;
  std::set<std::string> used, names;
  for (const auto& f : files) {
    if (core::lower_extension(f.string()) != motion_ext) continue;
    const std::string stem = f.stem().string();
    const std::string key = music_key ? music_key(stem) : stem;
    auto it = audio.find(key);
    if (key.empty() || it == audio.end()) {
      d.unpaired.push_back({f.string(), "no music file named " + (key.empty() ? stem : key) + ".(wav|flac|ogg|mp3)"});
      continue;
    }
    if (it->second.size() > 1) {
      d.unpaired.push_back({f.string(), "several music files are named " + key + ": " + it->second[0] + ", " +
                                            it->second[1]});
      continue;
    }
    if (!names.insert(stem).second) {
      d.unpaired.push_back({f.string(), "another motion file has the same name " + stem});
      continue;
    }
    used.insert(key);
    d.pairs.push_back({stem, it->second[0], f.string(), "", ""});
  }
  if (report_unused_audio)
    for (const auto& [stem, paths] : audio)
      if (!used.count(stem))
        for (const auto& p : paths) d.unpaired.push_back({p, "no motion file named " + stem + motion_ext});
  std::sort(d.pairs.begin(), d.pairs.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return d;
}

Discovery discover_synth(const fs::path& root) {
  const fs::path index = root / "index.json";
  std::ifstream in(index);
  if (!in) throw std::runtime_error(index.string() + ": cannot open (is this a `dancenet synth` folder?)");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
    if (j.at("format") != "dancenet-synth") throw std::runtime_error("not a dancenet-synth index");
  } catch (const std::exception& e) {
    throw std::runtime_error(index.string() + ": " + e.what());
  }
  // Several dances of one song are items that share its music file (each with its own id,
  // motion and beats); they are all kept, and the split keeps them together (assemble.hpp).
  Discovery d;
  std::set<std::string> ids;
  for (const auto& item : j.value("items", nlohmann::json::array())) {
    try {
      PairSource p{item.at("id"), item.at("music"), item.at("motion"), item.at("beats"), item.value("style", "")};
      for (const std::string* f : {&p.music, &p.motion, &p.true_beats})
        if (!fs::is_regular_file(root / *f)) {
          d.unpaired.push_back({*f, "listed in index.json but missing"});
          p.name.clear();
        }
      if (!p.name.empty() && !ids.insert(p.name).second) {
        d.unpaired.push_back({p.motion, "another item of index.json has the same id " + p.name});
        p.name.clear();
      }
      if (!p.name.empty()) d.pairs.push_back(std::move(p));
    } catch (const nlohmann::json::exception& e) {
      d.unpaired.push_back({index.string(), std::string("malformed item: ") + e.what()});
    }
  }
  std::sort(d.pairs.begin(), d.pairs.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return d;
}

}  // namespace

Discovery discover_pairs(Format format, const std::string& root_dir) {
  const fs::path root(root_dir);
  if (!fs::is_directory(root)) throw std::runtime_error(root_dir + ": not a folder");
  switch (format) {
    case Format::kPhantomDance: return pair_by_stem(root, ".json", nullptr, true);
    case Format::kBvh: return pair_by_stem(root, ".bvh", nullptr, true);
    case Format::kAistpp: return pair_by_stem(root, ".pkl", [](const std::string& s) { return aistpp_music_id(s); }, false);
    case Format::kSynth: return discover_synth(root);
  }
  throw std::runtime_error("unknown format");
}

}  // namespace dancenet::data
