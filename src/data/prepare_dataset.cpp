// The whole `prepare` run: discovery, resumable per-pair work, assembly (see prepare.hpp).
#include "dancenet/data/assemble.hpp"
#include "dancenet/core/atomic_file.hpp"
#include "dancenet/core/threads.hpp"
#include "dancenet/data/prepare.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>

namespace dancenet::data {

namespace fs = std::filesystem;
using nlohmann::json;

json PrepareSummary::to_json() const {
  json skips = json::array();
  for (const auto& s : skipped) skips.push_back({{"file", s.file}, {"reason", s.reason}});
  return {{"pairs", pairs},           {"prepared", prepared},   {"reused", reused},
          {"skipped", skipped.size()}, {"skips", skips},         {"train_songs", train_songs},
          {"test_songs", test_songs}, {"windows", windows},     {"beats", beats},
          {"mean_beat_f_measure", mean_beat_f_measure}};
}

namespace {

// What a part depends on: the pair's files (size, mtime) and the options that shape it.
std::string fingerprint(const PairSource& p, const PrepareOptions& o) {
  std::string f = std::string(format_name(o.format)) + "|S" + std::to_string(o.subwindows) + "|fit" +
                  std::to_string(int(o.fit)) + "|tol" + std::to_string(o.length_tolerance_s);
  for (const std::string* rel : {&p.music, &p.motion, &p.true_beats}) {
    if (rel->empty()) continue;
    const fs::path path = fs::path(o.root) / *rel;
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    const auto time = fs::last_write_time(path, ec).time_since_epoch().count();
    f += "|" + *rel + ":" + std::to_string(ec ? 0 : size) + ":" + std::to_string(ec ? 0 : time);
  }
  return f;
}

std::string part_stem(const fs::path& dir, const std::string& name) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a64(name.data(), name.size())));
  return (dir / hex).string();
}

// A part left by an earlier run for the same inputs: the song, or the reason it was skipped.
bool reuse_part(const std::string& stem, const std::string& print, SongData& song, std::string& skip_reason) {
  std::error_code ec;
  if (fs::exists(stem + ".skip", ec)) {
    std::ifstream in(stem + ".skip");
    const json j = json::parse(in, nullptr, false);
    if (j.is_object() && j.value("fingerprint", "") == print) {
      skip_reason = j.value("reason", "");
      return true;
    }
  }
  if (fs::exists(stem + ".part", ec)) {
    try {
      const Cache part = Cache::open(stem + ".part");
      if (part.num_songs() == 1 && part.summary().value("fingerprint", "") == print) {
        song = part.song_data(0);
        return true;
      }
    } catch (const std::runtime_error&) {
      // A damaged part (e.g. from a full disk) is simply redone.
    }
  }
  return false;
}

}  // namespace

PrepareSummary prepare_dataset(const PrepareOptions& o) {
  if (o.out.empty()) throw std::runtime_error("--out is required");
  if (o.subwindows < 1 || o.subwindows > 16) throw std::runtime_error("sub-windows must be in 1..16");
  song_windows(0, 0, o.window);  // validates the window spec before any work
  split_by_song({}, o.test_fraction);
  const Discovery found = discover_pairs(o.format, o.root);
  PrepareSummary sum;
  sum.pairs = static_cast<int>(found.pairs.size());
  for (const auto& u : found.unpaired) {
    std::fprintf(stderr, "warning: skipping %s: %s\n", u.file.c_str(), u.reason.c_str());
    sum.skipped.push_back({u.file, u.reason});
  }
  if (found.pairs.empty())
    throw std::runtime_error(o.root + ": no " + format_name(o.format) + " music–dance pairs found (" +
                             std::to_string(found.unpaired.size()) + " unpaired files; layouts in docs/data.md)");
  const fs::path parts = o.out + ".parts";
  fs::create_directories(parts);

  // Pairs are independent: prepared on every core (OMP_NUM_THREADS), each writing its own
  // part file. The songs and skips are kept in discovery order, so the cache does not depend
  // on the number of threads; warnings appear as pairs finish.
  const int n = static_cast<int>(found.pairs.size());
  std::vector<SongData> prepared(n);
  std::vector<std::string> reasons(n);
  std::vector<char> reused(n, 0);
  Progress progress("prepare", sum.pairs, stderr, o.progress, 5.0);
  long done = 0;
  std::mutex report;
  core::parallel_for_each(n, [&](int i) {
    const PairSource& pair = found.pairs[i];
    const std::string stem = part_stem(parts, pair.name), print = fingerprint(pair, o);
    reused[i] = reuse_part(stem, print, prepared[i], reasons[i]);
    if (!reused[i]) {
      try {
        prepared[i] = prepare_pair(pair, o);
        CacheContents part;
        part.subwindows = o.subwindows;
        part.songs.push_back(prepared[i]);
        part.splits.push_back(Split::kTrain);
        part.summary = {{"fingerprint", print}};
        write_cache(stem + ".part", part);
      } catch (const std::runtime_error& e) {  // the pair is skipped; other errors end the run
        reasons[i] = e.what();
        core::write_file_atomically(stem + ".skip", json{{"fingerprint", print}, {"reason", reasons[i]}}.dump());
      }
    }
    const std::lock_guard<std::mutex> lock(report);  // a lock an exception releases, unlike omp critical
    if (!reasons[i].empty()) {
      if (progress.mode() == Progress::Mode::kBar) std::fprintf(stderr, "\r\033[K");  // clear the bar first
      std::fprintf(stderr, "warning: skipping %s: %s\n", pair.motion.c_str(), reasons[i].c_str());
    }
    progress.update(++done, pair.name);
  });
  std::vector<SongData> songs;
  for (int i = 0; i < n; ++i) {
    if (reasons[i].empty()) {
      sum.reused += reused[i];
      songs.push_back(std::move(prepared[i]));
    } else {
      sum.skipped.push_back({found.pairs[i].motion, reasons[i]});
    }
  }
  progress.finish(std::to_string(songs.size()) + " prepared, " + std::to_string(sum.skipped.size()) + " skipped");
  if (songs.empty())
    throw std::runtime_error(o.root + ": no usable music–dance pair (" + std::to_string(sum.skipped.size()) +
                             " skipped; see the warnings above)");

  sum.prepared = static_cast<int>(songs.size());
  double f_sum = 0;
  int f_count = 0;
  for (const auto& s : songs) {
    sum.beats += s.num_beats();
    if (s.beat_f_measure >= 0) f_sum += s.beat_f_measure, ++f_count;
  }
  if (f_count) sum.mean_beat_f_measure = f_sum / f_count;
  CacheContents c = assemble_cache(std::move(songs), o.window, o.test_fraction, o.subwindows);
  for (Split s : c.splits) (s == Split::kTest ? sum.test_songs : sum.train_songs)++;
  sum.windows = static_cast<int>(c.windows.size());
  c.summary = sum.to_json();
  c.summary["format"] = format_name(o.format);
  c.summary["root"] = fs::absolute(o.root).string();
  write_cache(o.out, c);
  if (!o.keep_parts) fs::remove_all(parts);
  return sum;
}

}  // namespace dancenet::data
