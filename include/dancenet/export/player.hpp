// The web player: one self-contained .html file that plays dances with their song in any
// browser, offline from disk. It holds three.js (the npm package pinned in tools/consumers,
// inlined as ES modules through an import map of data: URLs), each dance as the .glb
// write_gltf writes (base64), the song re-encoded as mono Ogg Vorbis, and the beats and bars
// for the timeline. The audio element's clock drives the animation: every frame poses the
// characters at audio.currentTime, so sound and motion cannot drift apart.
//
// The page's controls: play/pause (also the space bar), a timeline with beat and bar marks to
// click or drag, speed 0.5×/1×, an orbit camera (drag, wheel), a floor with shadows. For
// tests and scripts it exposes a read-only `window.dancenet` (docs/export.md, "Web player").
#pragma once

#include "dancenet/motion/motion.hpp"

#include <string>
#include <vector>

namespace dancenet::audio {
struct BarModel;  // audio/bars.hpp: export's use of audio stays private to it
}

namespace dancenet::exporter {

struct PlayerDancer {
  std::string label;                      // shown above the character when there are several
  const motion::Motion* motion = nullptr;  // frame k at k/fps seconds of the song
};

struct PlayerOptions {
  std::string music;             // the song file (anything audio::load_audio reads); required
  double vorbis_quality = 0.1;   // audio::encode_ogg_vorbis's quality: ≈ 30 kbit/s mono 22.05 kHz
  const audio::BarModel* bar_model = nullptr;  // the timeline's bars by this model; nullptr: the shipped one
};

// Writes the page to `path` (.html), atomically. Several dancers stand side by side on one
// floor, 1.5 m apart, left to right in the order given, each dance centred on its place (its
// mean pelvis position) and tinted its own colour. The
// timeline's beats are the first dancer's motion.beats, or the song's tracked beats when it
// has none (a BVH); its bars come from audio::track_bars on the song (options.bar_model). Throws
// std::runtime_error with one line naming the file and the problem: not .html, no dancer, no
// song, an unreadable song, a bad motion (as write_gltf), or three.js not installed.
void write_player(const std::string& path, const std::vector<PlayerDancer>& dancers, const PlayerOptions& options);

// Throws (one line naming `path`) when `path` does not end in .html or the page's own files
// are missing: three.js (where tools/setup installs it) or the page template.
// export::check_export calls it for .html, so `dancenet generate` says so before any work, and
// so do `dancenet view` and the C API's dancenet_export_player for the page they are asked for.
void check_player(const std::string& path);

}  // namespace dancenet::exporter
