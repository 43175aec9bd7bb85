// `dancenet view MOTION --music SONG --out PAGE.html [--compare MOTION2 ...] [--bar-model FILE]`: any motion
// file the program reads (our JSON, PhantomDance JSON, AIST++ .pkl, BVH) as the web player
// (export/player.hpp), several side by side with --compare: ground truth beside generated
// and retargeted dances. Option checks and file reading only.
#include "cli/command.hpp"

#include "dancenet/audio/bar_model_file.hpp"
#include "dancenet/export/player.hpp"
#include "dancenet/generate/song_file.hpp"
#include "dancenet/motion/formats.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dancenet::cli {
namespace {

struct ViewArgs {
  std::string motion, music, out;
  std::vector<std::string> compare;
  std::string bar_model;  // the timeline's bars by this bar model file (audio::read_bar_model)
};

int run_view(const ViewArgs& a) {
  exporter::check_player(a.out);  // a page's name, before the folder and format checks
  generate::check_dance_output(a.out, exporter::Sampling::linear, a.music);  // its folder exists
  std::optional<audio::BarModel> bar_model;
  if (!a.bar_model.empty()) bar_model = audio::read_bar_model(a.bar_model);
  std::vector<std::string> files{a.motion};
  files.insert(files.end(), a.compare.begin(), a.compare.end());
  std::vector<motion::Motion> motions;
  for (const std::string& f : files) motions.push_back(motion::read_motion(f));
  std::vector<exporter::PlayerDancer> dancers;
  for (size_t i = 0; i < files.size(); ++i)
    dancers.push_back({std::filesystem::path(files[i]).stem().string(), &motions[i]});
  exporter::PlayerOptions options;
  options.music = a.music;
  if (bar_model) options.bar_model = &*bar_model;
  exporter::write_player(a.out, dancers, options);
  std::fprintf(stderr, "dancenet: %zu dance(s) with %s -> %s\n", dancers.size(), a.music.c_str(), a.out.c_str());
  return 0;
}

const Command command{
    "view", "Write a web page that plays motion files with their song (several side by side with --compare)", kView,
    [](CLI::App& sub) -> Runner {
      auto a = std::make_shared<ViewArgs>();
      sub.add_option("motion", a->motion, "Motion file (our JSON, PhantomDance JSON, AIST++ .pkl, BVH)")->required();
      sub.add_option("--music", a->music, "The song the dance is on (WAV, FLAC, OGG, MP3)")->required();
      sub.add_option("--out", a->out, "Output page (.html)")->required();
      sub.add_option("--compare", a->compare, "More motion files to stand beside the first, on the same song");
      sub.add_option("--bar-model", a->bar_model, "Mark the timeline's bars with this bar model file (`dancenet fit-bars --model`)");
      return [a] { return run_view(*a); };
    }};

}  // namespace
}  // namespace dancenet::cli
