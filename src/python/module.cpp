// `import dancenet`: the Python module, a pybind11 layer over libdancenet: its C API
// (include/dancenet/dancenet.h) for audio, generation and export, its C++ API for what the C
// API does not offer (`fit`, the `eval` metrics), so Python gets the library's results and
// messages exactly. Numpy arrays in and out; the GIL is released while the library computes; a
// failed call raises ValueError (bad argument, no dance possible), OSError (files) or
// MemoryError with the library's one-line message, the command line's own.
#include <dancenet/dancenet.h>
#include <dancenet/audio/beats.hpp>
#include <dancenet/audio/features.hpp>
#include <dancenet/eval/evaluate.hpp>
#include <dancenet/eval/from_motion.hpp>
#include <dancenet/motion/fit_report.hpp>
#include <dancenet/motion/formats.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace py = pybind11;

namespace {

// Raises the Python exception for a failed status.
void check(dancenet_status s) {
  if (s == DANCENET_OK) return;
  const std::string message = dancenet_last_error();
  if (s == DANCENET_ERROR_IO) {
    PyErr_SetString(PyExc_OSError, message.c_str());
    throw py::error_already_set();
  }
  if (s == DANCENET_ERROR_MEMORY) throw std::bad_alloc();
  throw py::value_error(message);
}

// A call into the library with the GIL released: the status, raised after the GIL is back.
template <class Call>
void call(Call&& c) {
  dancenet_status s;
  {
    py::gil_scoped_release release;
    s = c();
  }
  check(s);
}

// Runs `step` (C++ API work, no Python objects) with the GIL released; a std::exception it
// throws becomes Python's `kind` (PyExc_OSError, PyExc_ValueError) with its message.
template <class Step>
auto without_gil(PyObject* kind, Step&& step) -> decltype(step()) {
  std::string message;
  {
    py::gil_scoped_release release;
    try {
      return step();
    } catch (const std::bad_alloc&) {
      throw;  // MemoryError
    } catch (const std::exception& e) {
      message = e.what();
    }
  }
  PyErr_SetString(kind, message.c_str());
  throw py::error_already_set();
}

struct FreeBlock {
  void operator()(void* p) const { dancenet_free(p); }
};

// A library block as a numpy array of `shape`, copied (the block is released here).
template <class T>
py::array_t<T> array_of(T* block, std::vector<py::ssize_t> shape) {
  std::unique_ptr<T, FreeBlock> owned(block);
  py::array_t<T> out(shape);
  size_t n = 1;
  for (py::ssize_t d : shape) n *= size_t(d);
  std::copy(block, block + n, out.mutable_data());
  return out;
}

// Samples as the C API takes them: 1-D mono, or 2-D frames × channels (interleaved).
struct Pcm {
  py::array_t<float, py::array::c_style | py::array::forcecast> data;
  size_t frames = 0;
  int channels = 1;
};

Pcm pcm_of(const py::array& samples) {
  Pcm p{py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(samples)};
  if (!p.data) throw py::value_error("samples must be an array of numbers");
  if (p.data.ndim() == 1) {
    p.frames = size_t(p.data.shape(0));
  } else if (p.data.ndim() == 2) {
    p.frames = size_t(p.data.shape(0));
    p.channels = int(p.data.shape(1));
  } else {
    throw py::value_error("samples must be 1-D (mono) or 2-D (frames x channels), not " + std::to_string(p.data.ndim()) + "-D");
  }
  return p;
}

double rate_of(const std::optional<double>& rate) {
  if (!rate) throw py::value_error("rate (Hz) is needed with samples");
  return *rate;
}

// An open checkpoint; the default model is opened once and kept.
class Model {
 public:
  explicit Model(const std::optional<std::string>& path) {
    const std::string p = path.value_or("");
    call([&] { return dancenet_model_open(p.c_str(), &m_); });
  }
  ~Model() { dancenet_model_free(m_); }
  Model(const Model&) = delete;
  Model& operator=(const Model&) = delete;
  const dancenet_model* get() const { return m_; }

 private:
  dancenet_model* m_ = nullptr;
};

std::shared_ptr<Model> default_model() {
  static std::shared_ptr<Model> m;
  if (!m) m = std::make_shared<Model>(std::nullopt);
  return m;
}

// A copy of a view into a library handle as a numpy array of `shape` (empty: 1-D, as many as
// the view has).
template <class T, class Handle>
py::array_t<T> view_array(const Handle* h, dancenet_status (*get)(const Handle*, const T**, size_t*),
                          std::vector<py::ssize_t> shape = {}) {
  const T* data = nullptr;
  size_t n = 0;
  check(get(h, &data, &n));
  if (shape.empty()) shape = {py::ssize_t(n)};
  py::array_t<T> out(shape);
  std::copy(data, data + n, out.mutable_data());
  return out;
}

// A generated dance: numpy arrays of its frames, beats and key poses, and export().
class Dance {
 public:
  explicit Dance(dancenet_dance* d) : d_(d) {
    check(dancenet_dance_get_info(d_, &info_));
    for (int j = 0; j < info_.joints; ++j) {
      const char* name = nullptr;
      int parent = 0;
      check(dancenet_dance_joint(d_, j, &name, &parent, nullptr));
      names_.emplace_back(name);
      parents_.push_back(parent);
    }
  }
  ~Dance() { dancenet_dance_free(d_); }
  Dance(const Dance&) = delete;
  Dance& operator=(const Dance&) = delete;

  template <class T>
  py::array_t<T> view(dancenet_status (*get)(const dancenet_dance*, const T**, size_t*), std::vector<py::ssize_t> shape) const {
    return view_array(d_, get, std::move(shape));
  }

  const dancenet_dance* get() const { return d_; }
  const dancenet_dance_info& info() const { return info_; }

  // The dance as the C++ API's motion::Motion (skeleton, frames, beats), from the C API's views.
  dancenet::motion::Motion motion() const {
    dancenet::motion::Motion m;
    m.fps = float(info_.fps);
    m.skeleton.names = names_;
    m.skeleton.parents = parents_;
    for (int j = 0; j < info_.joints; ++j) {
      Eigen::Vector3f offset;
      const char* name = nullptr;
      check(dancenet_dance_joint(d_, j, &name, nullptr, offset.data()));
      m.skeleton.offsets.push_back(offset);
    }
    const float* p = nullptr;
    size_t n = 0;
    check(dancenet_dance_root_positions(d_, &p, &n));
    for (size_t i = 0; i < n; i += 3) m.root_positions.emplace_back(p[i], p[i + 1], p[i + 2]);
    check(dancenet_dance_rotations(d_, &p, &n));
    for (size_t i = 0; i < n; i += 4) m.local_rotations.emplace_back(p[i + 3], p[i], p[i + 1], p[i + 2]);  // w x y z
    const double* b = nullptr;
    check(dancenet_dance_beat_times(d_, &b, &n));
    m.beats.assign(b, b + n);
    return m;
  }
  const std::vector<std::string>& joint_names() const { return names_; }
  const std::vector<int>& parents() const { return parents_; }

 private:
  dancenet_dance* d_;
  dancenet_dance_info info_{};
  std::vector<std::string> names_;
  std::vector<int> parents_;
};

dancenet_sampling sampling_of(const std::string& s) {
  if (s == "linear") return DANCENET_SAMPLING_LINEAR;
  if (s == "curves") return DANCENET_SAMPLING_CURVES;
  throw py::value_error("sampling must be 'linear' or 'curves', not '" + s + "'");
}

using Music = std::variant<std::string, py::array>;
using ModelArg = std::variant<std::monostate, std::string, std::shared_ptr<Model>>;

// A row-major copy of `m` as a numpy array of `shape` (as many values).
py::array_t<double> matrix_array(const Eigen::MatrixXd& m, std::vector<py::ssize_t> shape) {
  py::array_t<double> out(shape);
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(out.mutable_data(), m.rows(), m.cols()) = m;
  return out;
}

// Seconds (beat times) from a 1-D array or a list of numbers; `name` for the message.
std::vector<double> times_of(const py::handle& a, const char* name) {
  const auto t = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!t || t.ndim() != 1) throw py::value_error(std::string(name) + " must be a 1-D array of times in seconds");
  return std::vector<double>(t.data(), t.data() + t.shape(0));
}

// The caller's `beats` as the C options' beats and beat_count (either options struct). An
// empty list stays the caller's list (a pointer that is not NULL, which would mean "none
// given"), so it is refused as too few beats rather than tracked.
template <class Options>
void give_beats(Options& o, const std::optional<py::object>& beats, std::vector<double>& given) {
  if (!beats) return;
  static const double none = 0;
  given = times_of(*beats, "beats");
  o.beats = given.empty() ? &none : given.data();
  o.beat_count = given.size();
}

// Runs the library's call for a music file, or its call for samples with their rate.
template <class FileCall, class PcmCall>
void call_on_music(const Music& music, std::optional<double> rate, FileCall&& file, PcmCall&& pcm) {
  if (const auto* path = std::get_if<std::string>(&music)) {
    if (rate) throw py::value_error("rate is for samples; a file has its own");
    call([&] { return file(path->c_str()); });
  } else {
    const Pcm p = pcm_of(std::get<py::array>(music));
    const double r = rate_of(rate);
    const float* samples = p.data.data();
    call([&] { return pcm(samples, p.frames, p.channels, r); });
  }
}

std::unique_ptr<Dance> generate(const Music& music, std::optional<double> rate, uint64_t seed, const ModelArg& model,
                                int fps, float variation, std::optional<double> tempo, const std::optional<py::object>& beats,
                                const std::optional<std::string>& bar_model) {
  std::shared_ptr<Model> m;
  if (const auto* path = std::get_if<std::string>(&model)) m = std::make_shared<Model>(*path);
  else if (const auto* given = std::get_if<std::shared_ptr<Model>>(&model)) m = *given;
  else m = default_model();
  dancenet_options o;
  check(dancenet_options_init(&o));
  o.seed = seed;
  o.fps = fps;
  o.variation = variation;
  o.tempo_bpm = tempo.value_or(0);
  std::vector<double> given;
  give_beats(o, beats, given);
  if (bar_model) o.bar_model = bar_model->c_str();
  dancenet_dance* d = nullptr;
  call_on_music(
      music, rate, [&](const char* path) { return dancenet_generate_file(m->get(), path, &o, &d); },
      [&](const float* s, size_t frames, int channels, double r) {
        return dancenet_generate_pcm(m->get(), s, frames, channels, r, &o, &d);
      });
  return std::make_unique<Dance>(d);
}

struct FreeRhythm {
  void operator()(dancenet_rhythm* r) const { dancenet_rhythm_free(r); }
};

// `dancenet beats --json` for a file or samples: the C API's dancenet_rhythm as a dict.
py::dict rhythm(const Music& music, std::optional<double> rate, std::optional<double> tempo,
                const std::optional<py::object>& beats, const std::optional<std::string>& bar_model) {
  dancenet_rhythm_options o;
  check(dancenet_rhythm_options_init(&o));
  o.tempo_bpm = tempo.value_or(0);
  std::vector<double> given;
  give_beats(o, beats, given);
  if (bar_model) o.bar_model = bar_model->c_str();
  dancenet_rhythm* made = nullptr;
  call_on_music(
      music, rate, [&](const char* path) { return dancenet_rhythm_file(path, &o, &made); },
      [&](const float* s, size_t frames, int channels, double r) { return dancenet_rhythm_pcm(s, frames, channels, r, &o, &made); });
  const std::unique_ptr<dancenet_rhythm, FreeRhythm> owned(made);
  dancenet_rhythm_info info;
  check(dancenet_rhythm_get_info(made, &info));
  py::dict d;
  d["tempo_bpm"] = info.tempo_bpm;
  d["beats"] = view_array(made, dancenet_rhythm_beat_times);
  d["confidence"] = info.confidence;
  d["beats_per_bar"] = info.beats_per_bar;
  d["bar_confidence"] = info.bar_confidence;
  d["downbeats"] = view_array(made, dancenet_rhythm_downbeats);
  d["beat_in_bar"] = view_array(made, dancenet_rhythm_beat_in_bar);
  d["beat_in_phrase"] = view_array(made, dancenet_rhythm_beat_in_phrase);
  d["phrase_starts"] = view_array(made, dancenet_rhythm_phrase_starts);
  return d;
}

// `dancenet fit MOTION (--music | --beats | --interval) [--start-frame] --json` (motion/fit_report.hpp).
py::object fit(const std::string& motion_path, const std::optional<std::string>& music, const std::optional<py::object>& beats,
               std::optional<double> interval, int start_frame) {
  if (int(music.has_value()) + int(beats.has_value()) + int(interval.has_value()) != 1)
    throw py::value_error("fit: give one of music, beats or interval");
  if (interval && !(*interval > 0)) throw py::value_error("interval must be a positive number of seconds, not " + std::to_string(*interval));
  if (start_frame < 0) throw py::value_error("start_frame must be >= 0, not " + std::to_string(start_frame));
  dancenet::motion::FitKeys keys;
  if (beats) {
    keys.times = times_of(*beats, "beats");
    for (size_t i = 0; i < keys.times.size(); ++i)
      if (!std::isfinite(keys.times[i]) || (i > 0 && keys.times[i] <= keys.times[i - 1]))
        throw py::value_error("beats: beat times must be finite and increasing");
  }
  if (interval) keys.interval = *interval;
  const dancenet::motion::Motion m = without_gil(PyExc_OSError, [&] { return dancenet::motion::read_motion(motion_path); });
  if (music) {
    keys.music = *music;
    keys.times = without_gil(PyExc_OSError, [&] {
      return dancenet::audio::track_beats(dancenet::audio::analyze_file(*music)).beats;
    });
  }
  const nlohmann::json report =
      without_gil(PyExc_ValueError, [&] { return dancenet::motion::fit_report(m, motion_path, start_frame, keys); });
  return py::module_::import("json").attr("loads")(report.dump());
}

// One dance of `evaluate`: a Dance, or a dict of numpy arrays (positions T x J x 3, optional
// parameters T x J x 7, beats, fps, name).
dancenet::eval::Sequence sequence_of(const py::handle& item, const std::string& where) {
  if (py::isinstance<Dance>(item)) {
    const Dance& d = item.cast<const Dance&>();
    return dancenet::eval::sequence_from_motion(d.motion(), where);
  }
  if (!py::isinstance<py::dict>(item)) throw py::value_error(where + ": a dancenet.Dance or a dict of arrays, not " + std::string(py::str(item.get_type())));
  const py::dict d = item.cast<py::dict>();
  dancenet::eval::Sequence s;
  s.name = d.contains("name") ? d["name"].cast<std::string>() : where;
  if (!d.contains("positions")) throw py::value_error(where + ": no 'positions' (frames x joints x 3)");
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  const Array pos = Array::ensure(d["positions"]);
  if (!pos || pos.ndim() != 3 || pos.shape(2) != 3)
    throw py::value_error(where + ": 'positions' must be frames x joints x 3");
  s.joints = int(pos.shape(1));
  s.positions = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      pos.data(), pos.shape(0), 3 * pos.shape(1));
  if (d.contains("parameters") && !d["parameters"].is_none()) {
    const Array par = Array::ensure(d["parameters"]);
    if (!par || par.ndim() != 3 || par.shape(0) != pos.shape(0) || par.shape(1) != pos.shape(1) || par.shape(2) != 7)
      throw py::value_error(where + ": 'parameters' must be frames x joints x 7, as 'positions'");
    s.parameters = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        par.data(), par.shape(0), 7 * par.shape(1));
  }
  if (d.contains("beats") && !d["beats"].is_none()) s.beats = times_of(d["beats"], "beats");
  if (d.contains("fps")) s.fps = d["fps"].cast<double>();
  return s;
}

// `dancenet eval --motions G --reference R --json`'s table for dances in memory: generated[i]
// against ground_truth[i], each pair on the ground truth's music beats (else the generated's).
py::object evaluate(const py::sequence& generated, const py::sequence& ground_truth, const std::string& beat_align,
                    const std::string& npss) {
  if (generated.size() != ground_truth.size())
    throw py::value_error("generated has " + std::to_string(generated.size()) + " dances, ground_truth " +
                          std::to_string(ground_truth.size()) + "; they pair by index");
  if (npss != "power" && npss != "reference") throw py::value_error("npss must be 'power' or 'reference', not '" + npss + "'");
  dancenet::eval::EvalOptions options;
  options.beat_align = without_gil(PyExc_ValueError, [&] { return dancenet::eval::beat_align_variant(beat_align); });
  options.npss_spectrum = npss == "reference" ? dancenet::eval::NpssSpectrum::kReferenceRealPart : dancenet::eval::NpssSpectrum::kPower;
  std::vector<dancenet::eval::Sequence> g, r;
  for (size_t i = 0; i < generated.size(); ++i) {
    g.push_back(sequence_of(generated[i], "generated[" + std::to_string(i) + "]"));
    r.push_back(sequence_of(ground_truth[i], "ground_truth[" + std::to_string(i) + "]"));
    if (g.back().fps != r.back().fps)
      throw py::value_error("generated[" + std::to_string(i) + "] is at " + std::to_string(g.back().fps) + " fps, ground_truth[" +
                            std::to_string(i) + "] at " + std::to_string(r.back().fps) + "; give both at one rate");
    if (r.back().beats.empty()) r.back().beats = g.back().beats;
    if (r.back().beats.empty())
      throw py::value_error("ground_truth[" + std::to_string(i) + "]: no music beats (neither it nor generated[" +
                            std::to_string(i) + "] has beats)");
    g.back().beats = r.back().beats;
  }
  const nlohmann::json table =
      without_gil(PyExc_ValueError, [&] { return dancenet::eval::to_json(dancenet::eval::evaluate(g, r, options)); });
  return py::module_::import("json").attr("loads")(table.dump());
}

}  // namespace

PYBIND11_MODULE(dancenet, mod) {
  mod.doc() =
      "DanceNet3D: music in, a 3D dance out (libdancenet's C API).\n\n"
      "  dance = dancenet.generate('song.wav', seed=7)\n"
      "  dance.rotations        # frames x 24 joints x (x, y, z, w), parent-relative\n"
      "  dancenet.export(dance, 'dance.glb')\n\n"
      "Errors raise ValueError (bad input, no beat) or OSError (files) with the command line's message.";
  mod.attr("__version__") = dancenet_version();

  py::class_<Model, std::shared_ptr<Model>>(mod, "Model", "An open checkpoint, for generating many dances with one load.")
      .def(py::init<const std::optional<std::string>&>(), py::arg("path") = py::none(),
           "Opens a checkpoint with both stages (`dancenet train`'s model.safetensors); None: the default model.");

  py::class_<Dance>(mod, "Dance", "A generated dance: frame k is at k / fps seconds of the song (SMPL skeleton, metres, Y up).")
      .def_property_readonly("fps", [](const Dance& d) { return d.info().fps; })
      .def_property_readonly("frames", [](const Dance& d) { return d.info().frames; })
      .def_property_readonly("tempo_bpm", [](const Dance& d) { return d.info().tempo_bpm; })
      .def_property_readonly(
          "beat_confidence",
          [](const Dance& d) {
            double c = 0;
            check(dancenet_dance_beat_confidence(d.get(), &c));
            return c;
          },
          "How sure the beat tracker was of the dance's beats, 0..1: below 0.5 they (and the dance) may be at the "
          "wrong tempo or on the off-beat.")
      .def_property_readonly("joint_names", &Dance::joint_names, "The 24 SMPL joint names.")
      .def_property_readonly("parents", &Dance::parents, "Each joint's parent index (-1 for the root).")
      .def_property_readonly(
          "root_positions", [](const Dance& d) { return d.view(dancenet_dance_root_positions, {d.info().frames, 3}); },
          "frames x 3: the root joint's world position.")
      .def_property_readonly(
          "rotations",
          [](const Dance& d) { return d.view(dancenet_dance_rotations, {d.info().frames, d.info().joints, 4}); },
          "frames x joints x 4: each joint's rotation relative to its parent (x, y, z, w).")
      .def_property_readonly(
          "beats", [](const Dance& d) { return d.view(dancenet_dance_beat_times, {d.info().beats}); },
          "The song's beat times in seconds.")
      .def_property_readonly(
          "downbeats", [](const Dance& d) { return d.view(dancenet_dance_downbeats, {}); },
          "The song's downbeats in seconds (its bars at the dance's beats, by generate's bar_model; as the .json's "
          "\"bars\"); empty when the song is too short for two bars.")
      .def_property_readonly(
          "phrase_starts", [](const Dance& d) { return d.view(dancenet_dance_phrase_starts, {}); },
          "The starts of the song's phrases of two bars (the 8 counts of 4/4) in seconds, as the .json's "
          "\"phrases\".")
      .def_property_readonly(
          "joint_positions",
          [](const Dance& d) {
            const dancenet::eval::Sequence s = dancenet::eval::sequence_from_motion(d.motion(), "dance");
            return matrix_array(s.positions, {s.frames(), s.joints, 3});
          },
          "frames x joints x 3: each joint's world position (forward kinematics of the rotations), as `evaluate` reads it.")
      .def_property_readonly(
          "pose_vectors",
          [](const Dance& d) {
            const dancenet::eval::Sequence s = dancenet::eval::sequence_from_motion(d.motion(), "dance");
            return matrix_array(s.parameters, {s.frames(), s.joints, 7});
          },
          "frames x joints x 7: docs/design.md's pose vector per frame (position x, y, z; rotation x, y, z, w), "
          "as `evaluate` reads it.")
      .def_property_readonly(
          "key_poses", [](const Dance& d) { return d.view(dancenet_dance_key_poses, {d.info().beats, d.info().joints, 7}); },
          "beats x joints x 7: the pose at each beat (position x, y, z; parent-relative rotation x, y, z, w).");

  mod.def(
      "load_audio",
      [](const std::string& path, int rate) {
        float* s = nullptr;
        size_t n = 0;
        call([&] { return dancenet_load_audio(path.c_str(), rate, &s, &n); });
        return py::make_tuple(array_of(s, {py::ssize_t(n)}), rate ? rate : 22050);
      },
      py::arg("path"), py::arg("rate") = 0,
      "load_audio(path, rate=0) -> (samples, rate)\n\n"
      "Decodes a music file (WAV, FLAC, OGG, MP3), mixed to mono and resampled to `rate` Hz "
      "(0: 22050, the analysis rate). Raises OSError naming the file when it cannot be read.");

  mod.def(
      "beats",
      [](const py::array& samples, double rate) {
        const Pcm p = pcm_of(samples);
        double* t = nullptr;
        size_t n = 0;
        call([&] { return dancenet_beats(p.data.data(), p.frames, p.channels, rate, &t, &n); });
        return array_of(t, {py::ssize_t(n)});
      },
      py::arg("samples"), py::arg("rate"),
      "beats(samples, rate) -> numpy array of beat times in seconds\n\n"
      "`samples`: 1-D mono or 2-D frames x channels, any rate in (0, 768000] Hz. "
      "Raises ValueError for an empty buffer, NaN samples or a bad rate.");

  mod.def("rhythm", &rhythm, py::arg("music"), py::arg("rate") = py::none(), py::kw_only(), py::arg("tempo") = py::none(),
          py::arg("beats") = py::none(), py::arg("bar_model") = py::none(),
          "rhythm(music, rate=None, *, tempo=None, beats=None, bar_model=None) -> dict\n\n"
          "`dancenet beats --json`: the beats, bars and 8-count phrases of `music` (a file path, or samples with "
          "their `rate` in Hz). Returns {'tempo_bpm', 'beats', 'confidence', 'beats_per_bar', 'bar_confidence', "
          "'downbeats', 'beat_in_bar', 'beat_in_phrase', 'phrase_starts'}, times in seconds as numpy arrays; no "
          "pulse gives no beats. `tempo`: track at this tempo (30..400 BPM); `beats`: the bars of these beat times "
          "instead (not with `tempo`); `bar_model`: a bar model file (`dancenet fit-bars --model`) instead of the "
          "shipped one. Raises ValueError (bad samples, tempo or beats) or OSError (an unreadable song or bar "
          "model).");

  mod.def(
      "features",
      [](const py::array& samples, double rate) {
        const Pcm p = pcm_of(samples);
        float* f = nullptr;
        size_t rows = 0, cols = 0;
        call([&] { return dancenet_features(p.data.data(), p.frames, p.channels, rate, &f, &rows, &cols); });
        return array_of(f, {py::ssize_t(rows), py::ssize_t(cols)});
      },
      py::arg("samples"), py::arg("rate"),
      "features(samples, rate) -> frames x 52 numpy array\n\n"
      "`dancenet features`' frame features: 13 MFCC, 13 delta, 13 delta-delta, log energy, 12 chroma; "
      "frame t is centred at t * 512 / 22050 s.");

  mod.def("generate", &generate, py::arg("music"), py::arg("rate") = py::none(), py::arg("seed") = 0,
          py::arg("model") = py::none(), py::arg("fps") = 30, py::arg("variation") = 0.25f,
          py::arg("tempo") = py::none(), py::arg("beats") = py::none(), py::arg("bar_model") = py::none(),
          "generate(music, rate=None, seed=0, model=None, fps=30, variation=0.25, tempo=None, beats=None, "
          "bar_model=None) -> Dance\n\n"
          "`music`: a file path, or samples (1-D mono or 2-D frames x channels) with their `rate` in Hz. "
          "`model`: None (the default model), a checkpoint path or a dancenet.Model. "
          "`tempo`: track the beats at this tempo (30..400 BPM) instead of estimating it; `beats`: dance on "
          "these beat times in seconds (increasing, at least 2, within the song), not with `tempo` "
          "(`dancenet generate --tempo / --beats`). `bar_model`: a bar model file (`dancenet fit-bars --model`) "
          "that finds the dance's bars (Dance.downbeats, its .json and web player page; `generate --bar-model`) "
          "instead of the shipped one. The same song, seed and model give the dance "
          "`dancenet generate --seed` writes. Raises ValueError (no beat, bad samples, tempo, beats or "
          "options) or OSError (an unreadable song, model or bar model).");

  mod.def("fit", &fit, py::arg("motion"), py::kw_only(), py::arg("music") = py::none(), py::arg("beats") = py::none(),
          py::arg("interval") = py::none(), py::arg("start_frame") = 0,
          "fit(motion, *, music=None, beats=None, interval=None, start_frame=0) -> dict\n\n"
          "`dancenet fit MOTION --json`: fits the Hermite curves of every method between key poses of a motion "
          "file (.bvh, .json, .pkl) and measures how well each reconstructs it. The keys are at the beats "
          "tracked in `music` (a file), at `beats` (times in seconds) or every `interval` seconds; frames "
          "before `start_frame` are dropped. Returns {'frames', 'fps', 'intervals', 'joints', 'moving_joints', "
          "'methods': {name: {'rot_rms_deg', 'rot_max_deg', 'pos_rms_cm', 'pos_max_cm', 'seconds'}}}. "
          "Raises OSError (an unreadable motion or music file) or ValueError (fewer than 2 keys, bad beats).");

  mod.def("evaluate", &evaluate, py::arg("generated"), py::arg("ground_truth"), py::kw_only(),
          py::arg("beat_align") = "fact", py::arg("npss") = "power",
          "evaluate(generated, ground_truth, *, beat_align='fact', npss='power') -> dict\n\n"
          "The metrics of `dancenet eval --json` (docs/eval.md) for dances in memory: generated[i] is scored "
          "against ground_truth[i] (at least 2 pairs, the 24 SMPL joints). Each dance is a dancenet.Dance or a "
          "dict of numpy arrays: 'positions' (frames x joints x 3, world, metres), optionally 'parameters' "
          "(frames x joints x 7 pose vectors, for NPSS), 'beats' (seconds), 'fps' (30), 'name'. A pair is "
          "scored on the ground truth's beats, else the generated dance's. Returns {'metrics': {NPSS, PFD, "
          "VFD, PVar, BC, BA, FID_k, FID_g, Div_k, Div_g, PFC}, 'ground_truth': {...}, 'songs', 'options'}. "
          "Raises ValueError naming the dance and the problem.");

  mod.def(
      "export",
      [](const Dance& d, const std::string& path, const std::string& sampling) {
        const dancenet_sampling s = sampling_of(sampling);
        call([&] { return dancenet_export_file(d.get(), path.c_str(), s); });
      },
      py::arg("dance"), py::arg("path"), py::arg("sampling") = "linear",
      "export(dance, path, sampling='linear')\n\n"
      "Writes the dance in the format the extension names (.glb, .gltf, .fbx, .bvh, .json, .png, .html, .mp4 with "
      "the song's sound, .gif), atomically; byte for byte what `dancenet generate` writes. sampling='curves': "
      "glTF CUBICSPLINE keys.");

  mod.def(
      "export_player",
      [](const Dance& d, const std::string& path, const std::optional<std::string>& bar_model) {
        call([&] { return dancenet_export_player(d.get(), path.c_str(), bar_model ? bar_model->c_str() : nullptr); });
      },
      py::arg("dance"), py::arg("path"), py::arg("bar_model") = py::none(),
      "export_player(dance, path, bar_model=None)\n\n"
      "The web player page (.html) of a dance made from a music file, as `dancenet generate --out X.html "
      "--bar-model FILE` writes it: the timeline's bars by the bar model file `bar_model` (`dancenet fit-bars "
      "--model`; None or '': the dance's own, generate's bar_model, else the shipped model). Raises ValueError for a path not ending in .html or a dance "
      "made from samples (no song to embed), OSError for a missing or bad bar model file.");

  mod.def(
      "export_video",
      [](const Dance& d, const std::string& path, const std::optional<std::string>& music, int width, int height,
         double seconds) {
        call([&] {
          return dancenet_export_video(d.get(), path.c_str(), music ? music->c_str() : nullptr, width, height, seconds);
        });
      },
      py::arg("dance"), py::arg("path"), py::arg("music") = py::none(), py::arg("width") = 1280,
      py::arg("height") = 720, py::arg("seconds") = 0.0,
      "export_video(dance, path, music=None, width=1280, height=720, seconds=0)\n\n"
      "A video of the dance (.mp4 with the song's sound, .gif), as `dancenet generate --size WxH --seconds S` "
      "writes it. `music`: the song file for the sound (None: the file the dance was made from; a dance from "
      "samples needs it for an .mp4); `seconds` > 0: only the first seconds.");
}
