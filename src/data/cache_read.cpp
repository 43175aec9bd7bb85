// Opening the training-pair cache through mmap, with every bound checked (layout in cache.hpp).
#include "dancenet/data/cache.hpp"
#include "dancenet/data/cache_format.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>

namespace dancenet::data {

using nlohmann::json;

struct Cache::Impl {
  std::string path;
  const unsigned char* map = nullptr;
  size_t map_size = 0;
  const unsigned char* data = nullptr;  // start of the data section
  json header;
  struct Array {
    std::string dtype;
    std::vector<int64_t> shape;
    size_t offset = 0, bytes = 0;
  };
  std::map<std::string, Array> arrays;
  std::vector<Window> windows;
  int subwindows = 0;

  ~Impl() {
    if (map) ::munmap(const_cast<unsigned char*>(map), map_size);
  }
  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(path + ": " + what); }

  const Array& array(const std::string& name, const char* dtype, int64_t cols) const {
    auto it = arrays.find(name);
    if (it == arrays.end()) fail("corrupt cache: array " + name + " is missing");
    const Array& a = it->second;
    if (a.dtype != dtype) fail("corrupt cache: array " + name + " has dtype " + a.dtype);
    if (cols >= 0 && (a.shape.size() != 2 || a.shape[1] != cols))
      fail("corrupt cache: array " + name + " does not have " + std::to_string(cols) + " columns");
    return a;
  }
  int64_t rows(const std::string& name) const { return arrays.at(name).shape.at(0); }
  template <class T>
  const T* ptr(const std::string& name) const {
    return reinterpret_cast<const T*>(data + arrays.at(name).offset);
  }
};

namespace {

size_t dtype_size(const std::string& d) {
  if (d == "f32" || d == "i32") return 4;
  if (d == "f64") return 8;
  return 0;
}

}  // namespace

Cache Cache::open(const std::string& path) {
  static_assert(std::endian::native == std::endian::little, "the cache format is little-endian");
  auto impl = std::make_shared<Impl>();
  impl->path = path;
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) impl->fail(std::string("cannot open cache: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    impl->fail("not a regular file");
  }
  const size_t size = static_cast<size_t>(st.st_size);
  if (size < kCachePrelude) {
    ::close(fd);
    impl->fail("not a dancenet cache (file too short: " + std::to_string(size) + " bytes)");
  }
  void* m = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  ::close(fd);
  if (m == MAP_FAILED) impl->fail(std::string("cannot map cache: ") + std::strerror(errno));
  impl->map = static_cast<const unsigned char*>(m);
  impl->map_size = size;

  CachePrelude pre;
  std::memcpy(&pre, impl->map, sizeof pre);
  if (std::memcmp(pre.magic, kCacheMagic, 8) != 0) impl->fail("not a dancenet cache (bad magic)");
  if (pre.version != kCacheVersion)
    impl->fail("cache format version " + std::to_string(pre.version) + " is not supported (this build reads " +
               std::to_string(kCacheVersion) + "); run `dancenet prepare` again");
  if (pre.header_bytes > size - kCachePrelude || pre.data_bytes != size - kCachePrelude - pre.header_bytes)
    impl->fail("truncated or corrupt cache (sizes in the prelude do not match the file size " +
               std::to_string(size) + ")");
  if ((kCachePrelude + pre.header_bytes) % kCacheAlign != 0) impl->fail("corrupt cache: misaligned data section");
  impl->data = impl->map + kCachePrelude + pre.header_bytes;
  if (fnv1a64(impl->data, pre.data_bytes) != pre.data_hash)
    impl->fail("corrupt cache: data checksum mismatch (truncated or modified file)");

  try {
    impl->header = json::parse(impl->map + kCachePrelude, impl->map + kCachePrelude + pre.header_bytes);
  } catch (const std::exception& e) {
    impl->fail(std::string("corrupt cache header: ") + e.what());
  }
  const json& h = impl->header;
  try {
    if (h.at("format") != "dancenet-cache") impl->fail("not a dancenet cache (format field)");
    if (h.at("feature_dim").get<int>() != kFeatureDim || h.at("pose_dim").get<int>() != kPoseDim ||
        h.at("curve_dim").get<int>() != kCurveDim)
      impl->fail("cache dimensions differ from this build's (52 features, 168 pose, 1344 curve)");
    impl->subwindows = h.at("subwindows").get<int>();
    if (impl->subwindows < 1 || impl->subwindows > 64) impl->fail("corrupt cache: subwindows out of range");
    for (auto& [name, a] : h.at("arrays").items()) {
      Impl::Array arr;
      arr.dtype = a.at("dtype").get<std::string>();
      arr.shape = a.at("shape").get<std::vector<int64_t>>();
      arr.offset = a.at("offset").get<size_t>();
      arr.bytes = a.at("bytes").get<size_t>();
      const size_t es = dtype_size(arr.dtype);
      if (!es) impl->fail("corrupt cache: array " + name + " has unknown dtype " + arr.dtype);
      size_t n = 1;
      for (int64_t d : arr.shape) {
        if (d < 0 || d > (int64_t(1) << 40)) impl->fail("corrupt cache: array " + name + " has an absurd shape");
        n *= static_cast<size_t>(d);
      }
      if (arr.shape.empty() || n * es != arr.bytes || arr.offset % kCacheAlign != 0 || arr.offset > pre.data_bytes ||
          arr.bytes > pre.data_bytes - arr.offset)
        impl->fail("corrupt cache: array " + name + " lies outside the data section");
      impl->arrays[name] = arr;
    }
    const int64_t idim = int64_t(impl->subwindows) * kFeatureDim;
    const int64_t L = impl->array("beats", "f64", -1).shape[0];
    const int64_t K = impl->array("true_beats", "f64", -1).shape[0];
    if (impl->array("beat_features", "f32", kFeatureDim).shape[0] != L ||
        impl->array("key_poses", "f32", kPoseDim).shape[0] != L)
      impl->fail("corrupt cache: per-beat arrays disagree in length");
    const int64_t M = impl->array("interval_features", "f32", idim).shape[0];
    if (impl->array("curves", "f32", kCurveDim).shape[0] != M)
      impl->fail("corrupt cache: per-interval arrays disagree in length");
    const json& songs = h.at("songs");
    if (!songs.is_array() || impl->array("start_poses", "f32", kPoseDim).shape[0] != int64_t(songs.size()))
      impl->fail("corrupt cache: song table and start poses disagree");
    for (const json& s : songs) {
      const int64_t b = s.at("beats"), bb = s.at("beat_begin"), ib = s.at("interval_begin");
      const int64_t k = s.at("true_beats"), kb = s.at("true_beat_begin");
      for (const char* key : {"name", "style", "music", "motion"}) s.at(key).get<std::string>();
      for (const char* key : {"fps", "duration_s", "tempo_bpm", "beat_f_measure"}) s.at(key).get<double>();
      const std::string split = s.at("split");
      if (split != "train" && split != "test") impl->fail("corrupt cache: song split must be train or test");
      if (b < kMinBeats || bb < 0 || bb > L - b || ib < 0 || ib > M - (b - 1) || k < 0 || kb < 0 || kb > K - k)
        impl->fail("corrupt cache: song " + s.at("name").get<std::string>() + " lies outside the arrays");
    }
    const auto& wa = impl->array("windows", "i32", 3);
    const int32_t* w = impl->ptr<int32_t>("windows");
    for (int64_t i = 0; i < wa.shape[0]; ++i) {
      Window win{w[3 * i], w[3 * i + 1], w[3 * i + 2]};
      if (win.song < 0 || win.song >= int64_t(songs.size()) || win.start < 0 || win.beats < kMinBeats ||
          int64_t(win.start) + win.beats > songs[win.song].at("beats").get<int64_t>())
        impl->fail("corrupt cache: window " + std::to_string(i) + " lies outside its song");
      impl->windows.push_back(win);
    }
    h.at("window").at("beats").get<int>();
    h.at("window").at("hop").get<int>();
  } catch (const json::exception& e) {
    impl->fail(std::string("corrupt cache header: ") + e.what());
  }
  Cache c;
  c.impl_ = std::move(impl);
  return c;
}

const std::string& Cache::path() const { return impl_->path; }
const json& Cache::header() const { return impl_->header; }
int Cache::subwindows() const { return impl_->subwindows; }
int Cache::num_songs() const { return static_cast<int>(impl_->header.at("songs").size()); }
const std::vector<Window>& Cache::windows() const { return impl_->windows; }
const json& Cache::summary() const { return impl_->header.at("summary"); }

WindowSpec Cache::window_spec() const {
  const json& w = impl_->header.at("window");
  return {w.at("beats").get<int>(), w.at("hop").get<int>()};
}

SongView Cache::song(int index) const {
  if (index < 0 || index >= num_songs())
    throw std::runtime_error(impl_->path + ": song index " + std::to_string(index) + " out of range");
  const json& s = impl_->header.at("songs")[index];
  SongView v;
  v.info = &s;
  v.name = s.at("name");
  v.style = s.at("style");
  v.split = s.at("split") == "test" ? Split::kTest : Split::kTrain;
  v.fps = s.at("fps");
  v.beats = s.at("beats");
  v.intervals = v.beats - 1;
  const int64_t bb = s.at("beat_begin"), ib = s.at("interval_begin"), kb = s.at("true_beat_begin");
  v.num_true_beats = s.at("true_beats");
  v.beat_times = impl_->ptr<double>("beats") + bb;
  v.true_beats = impl_->ptr<double>("true_beats") + kb;
  v.beat_features = impl_->ptr<float>("beat_features") + bb * kFeatureDim;
  v.key_poses = impl_->ptr<float>("key_poses") + bb * kPoseDim;
  v.interval_features = impl_->ptr<float>("interval_features") + ib * interval_dim();
  v.curves = impl_->ptr<float>("curves") + ib * kCurveDim;
  v.start_pose = impl_->ptr<float>("start_poses") + int64_t(index) * kPoseDim;
  return v;
}

Stats Cache::stats(const std::string& kind) const {
  const std::string m = kind + "_mean", s = kind + "_std";
  if (!impl_->arrays.count(m) || !impl_->arrays.count(s))
    throw std::runtime_error(impl_->path + ": cache has no " + kind + " statistics (a part file?)");
  const auto& am = impl_->arrays.at(m);
  if (impl_->arrays.at(s).bytes != am.bytes || am.dtype != "f32" || impl_->arrays.at(s).dtype != "f32")
    throw std::runtime_error(impl_->path + ": corrupt cache: " + kind + " statistics");
  const size_t n = am.bytes / sizeof(float);
  Stats st;
  st.mean.assign(impl_->ptr<float>(m), impl_->ptr<float>(m) + n);
  st.std.assign(impl_->ptr<float>(s), impl_->ptr<float>(s) + n);
  return st;
}

SongData Cache::song_data(int index) const {
  const SongView v = song(index);
  SongData d;
  d.name = v.name;
  d.style = v.style;
  d.music = v.info->at("music");
  d.motion = v.info->at("motion");
  d.fps = v.fps;
  d.duration_s = v.info->at("duration_s");
  d.tempo_bpm = v.info->at("tempo_bpm");
  d.beat_f_measure = v.info->at("beat_f_measure");
  d.beats.assign(v.beat_times, v.beat_times + v.beats);
  d.true_beats.assign(v.true_beats, v.true_beats + v.num_true_beats);
  d.beat_features.assign(v.beat_features, v.beat_features + size_t(v.beats) * kFeatureDim);
  d.key_poses.assign(v.key_poses, v.key_poses + size_t(v.beats) * kPoseDim);
  d.interval_features.assign(v.interval_features, v.interval_features + size_t(v.intervals) * interval_dim());
  d.curves.assign(v.curves, v.curves + size_t(v.intervals) * kCurveDim);
  d.start_pose.assign(v.start_pose, v.start_pose + kPoseDim);
  return d;
}

}  // namespace dancenet::data
