// Export: a dance to a file or to memory in any of export's formats, as `dancenet generate`
// writes it (generate::export_dance). Memory goes through a file in a private temporary
// folder, so both are the same bytes by construction; its errors name the export, not that file.
#include "boundary.hpp"
#include "handles.hpp"

#include "dancenet/audio/bars.hpp"
#include "dancenet/export/player.hpp"
#include "dancenet/generate/song_file.hpp"

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>

namespace dancenet::capi {
namespace {

namespace fs = std::filesystem;

exporter::Sampling sampling_of(int s) {
  if (s == DANCENET_SAMPLING_LINEAR) return exporter::Sampling::linear;
  if (s == DANCENET_SAMPLING_CURVES) return exporter::Sampling::curves;
  throw Failure(DANCENET_ERROR_ARGUMENT, "sampling " + std::to_string(s) + " is neither linear (0) nor curves (1)");
}

// A video's sound is the dance's song file unless `video` names another (a PCM dance has none);
// a web player page embeds the song file (a PCM dance has none either) and marks its bars by the
// bar model file `bar_model`, read once the output is known good (NULL or "": the dance's own
// model, options.bar_model, else the shipped one).
void export_to(const dancenet_dance& d, const std::string& path, int sampling, exporter::VideoOptions video = {},
               const char* bar_model = nullptr) {
  const exporter::Sampling s = sampling_of(sampling);
  if (video.music.empty()) video.music = d.song_file;
  with_status(DANCENET_ERROR_ARGUMENT, [&] { generate::check_dance_output(path, s, d.song_file, video); });
  const std::optional<audio::BarModel> model = read_bar_model_option(bar_model);
  const audio::BarModel* bars = model ? &*model : d.bar_model ? &*d.bar_model : nullptr;
  with_status(DANCENET_ERROR_IO, [&] { generate::export_dance(path, d.dance, d.song_file, s, video, bars); });
}

// A folder of its own under the system's temporary folder, removed with everything in it.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string tmpl = (fs::temp_directory_path() / "dancenet-export-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw Failure(DANCENET_ERROR_IO, "cannot make a temporary folder in " + fs::temp_directory_path().string());
    path = tmpl;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// `message` with the scratch file `file` (quoted or not) called `name`: the caller gave no path.
std::string renamed(std::string message, const std::string& file, const std::string& name) {
  for (const std::string& from : {"'" + file + "'", file})
    for (size_t at; (at = message.find(from)) != std::string::npos;) message.replace(at, from.size(), name);
  return message;
}

}  // namespace
}  // namespace dancenet::capi

using dancenet::capi::boundary;
using dancenet::capi::Failure;
using dancenet::capi::require;

extern "C" {

dancenet_status dancenet_export_file(const dancenet_dance* dance, const char* path, int sampling) {
  return boundary([&] {
    require(dance, "dance");
    require(path, "path");
    dancenet::capi::export_to(*dance, path, sampling);
  });
}

dancenet_status dancenet_export_video(const dancenet_dance* dance, const char* path, const char* music_path, int width,
                                      int height, double seconds) {
  return boundary([&] {
    require(dance, "dance");
    require(path, "path");
    dancenet::exporter::VideoOptions video;
    if (width != 0 || height != 0) {  // checked with the rest by exporter::check_video
      video.width = width;
      video.height = height;
    }
    video.seconds = seconds;
    if (music_path) video.music = music_path;
    dancenet::capi::export_to(*dance, path, DANCENET_SAMPLING_LINEAR, video);
  });
}

dancenet_status dancenet_export_player(const dancenet_dance* dance, const char* path, const char* bar_model_path) {
  return boundary([&] {
    require(dance, "dance");
    require(path, "path");
    // A name that is not a page's is refused here: export_to would write it in its own format.
    dancenet::capi::with_status(DANCENET_ERROR_ARGUMENT, [&] { dancenet::exporter::check_player(path); });
    dancenet::capi::export_to(*dance, path, DANCENET_SAMPLING_LINEAR, {}, bar_model_path);
  });
}

dancenet_status dancenet_export_memory(const dancenet_dance* dance, const char* format, int sampling,
                                       void** data, size_t* size) {
  return boundary([&] {
    require(data, "data");
    *data = nullptr;
    require(dance, "dance");
    require(format, "format");
    require(size, "size");
    std::string ext = format;
    if (!ext.empty() && ext[0] == '.') ext.erase(0, 1);
    if (ext.empty() || ext.find_first_of("/.") != std::string::npos)
      throw Failure(DANCENET_ERROR_ARGUMENT, "format '" + std::string(format) + "' is not an extension such as glb or json");
    if (ext == "gltf") throw Failure(DANCENET_ERROR_ARGUMENT, "format gltf is two files; use glb in memory");
    const dancenet::capi::ScratchDir dir;
    const std::filesystem::path file = dir.path / ("dance." + ext);
    try {
      dancenet::capi::export_to(*dance, file.string(), sampling);
    } catch (const Failure& e) {
      throw Failure(e.status, dancenet::capi::renamed(e.what(), file.string(), "the ." + ext + " export in memory"));
    }
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in && !in.eof()) throw Failure(DANCENET_ERROR_IO, "the ." + ext + " export in memory: cannot read it back");
    void* block = std::malloc(bytes.size() ? bytes.size() : 1);
    if (!block) throw std::bad_alloc();
    std::memcpy(block, bytes.data(), bytes.size());
    *data = block;
    *size = bytes.size();
  });
}

}  // extern "C"
