// `dancenet fit MOTION (--music MUSIC | --beats FILE | --interval S) [--json]`: fits the
// Hermite curves of every method at the key times (the music's tracked beats, a beats file,
// or a fixed interval) and prints the reconstruction error per method (DESIGN.md's JSON with
// --json). Works on the motion's own skeleton; only moving joints are counted.
#include "cli/command.hpp"
#include "dancenet/audio/beats.hpp"
#include "dancenet/audio/features.hpp"
#include "dancenet/motion/fit_report.hpp"
#include "dancenet/motion/formats.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace dancenet::cli {
namespace {

using namespace dancenet::motion;

// Beat times from a file: one number per line (`dancenet beats` output) or the JSON of
// `dancenet beats --json` ({"beats": [...]}) or a bare JSON array.
std::vector<double> read_beats(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open beats file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::vector<double> beats;
  const size_t start = text.find_first_not_of(" \t\r\n");
  if (start != std::string::npos && (text[start] == '{' || text[start] == '[')) {
    try {
      const auto j = nlohmann::json::parse(text);
      beats = (j.is_object() ? j.at("beats") : j).get<std::vector<double>>();
    } catch (const std::exception& e) {
      throw std::runtime_error(path + ": bad beats JSON (" + e.what() + ")");
    }
  } else {
    std::istringstream lines(text);
    std::string line;
    int n = 0;
    while (std::getline(lines, line)) {
      ++n;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      try {
        size_t used = 0;
        beats.push_back(std::stod(line, &used));
        if (line.find_first_not_of(" \t\r", used) != std::string::npos) throw std::invalid_argument("");
      } catch (const std::exception&) {
        throw std::runtime_error(path + ": line " + std::to_string(n) + " is not a time in seconds");
      }
    }
  }
  for (size_t i = 0; i < beats.size(); ++i)
    if (!std::isfinite(beats[i]) || (i > 0 && beats[i] <= beats[i - 1]))
      throw std::runtime_error(path + ": beat times must be finite and increasing");
  return beats;
}

const Command command{
    "fit", "Fit Hermite curves between key poses and report the reconstruction error", kFit,
    [](CLI::App& sub) -> Runner {
      struct Opts {
        std::string motion, music, beats;
        double interval = 0;
        int start_frame = 0;
        bool json = false;
      };
      auto o = std::make_shared<Opts>();
      sub.add_option("motion", o->motion, "Motion file (.bvh, .json, .pkl)")->required();
      auto* mu = sub.add_option("--music", o->music, "Key times: the beats tracked in this music (as `dancenet beats`)");
      auto* b = sub.add_option("--beats", o->beats, "Key times: one second value per line, or beats --json output");
      auto* iv = sub.add_option("--interval", o->interval, "Key times every S seconds (motion without music)")
                     ->check(CLI::PositiveNumber);
      b->excludes(iv);
      mu->excludes(b);
      mu->excludes(iv);
      sub.add_option("--start-frame", o->start_frame,
                     "Drop the frames before this one (e.g. 1 for a file whose frame 0 is an added T-pose)")
          ->check(CLI::NonNegativeNumber);
      sub.add_flag("--json", o->json, "Print DESIGN.md's JSON object");
      return [o] {
        if (o->music.empty() && o->beats.empty() && !(o->interval > 0))
          throw std::runtime_error("fit: give --music MUSIC, --beats FILE or --interval S");
        const Motion m = read_motion(o->motion);
        FitKeys keys;
        if (!o->music.empty()) {
          keys.music = o->music;
          keys.times = audio::track_beats(audio::analyze_file(o->music)).beats;
        } else if (!o->beats.empty()) {
          keys.times = read_beats(o->beats);
        } else {
          keys.interval = o->interval;
        }
        const nlohmann::json out = fit_report(m, o->motion, o->start_frame, keys);
        if (o->json) {
          std::printf("%s\n", out.dump().c_str());
        } else {
          std::printf("%s: %d frames at %g fps, %d intervals, %d of %d joints move\n", o->motion.c_str(),
                      out["frames"].get<int>(), out["fps"].get<double>(), out["intervals"].get<int>(),
                      out["moving_joints"].get<int>(), out["joints"].get<int>());
          std::printf("%-8s %12s %12s %11s %11s %9s\n", "method", "rot_rms_deg", "rot_max_deg", "pos_rms_cm",
                      "pos_max_cm", "seconds");
          for (auto& [name, v] : out["methods"].items())
            std::printf("%-8s %12.3f %12.3f %11.3f %11.3f %9.3f\n", name.c_str(), v["rot_rms_deg"].get<double>(),
                        v["rot_max_deg"].get<double>(), v["pos_rms_cm"].get<double>(), v["pos_max_cm"].get<double>(),
                        v["seconds"].get<double>());
        }
        return 0;
      };
    }};

}  // namespace
}  // namespace dancenet::cli
