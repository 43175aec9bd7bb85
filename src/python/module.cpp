// `import dancenet`: the Python module, a pybind11 layer over libdancenet's C API
// (include/dancenet/dancenet.h), so Python gets the library's dances and messages exactly.
// Numpy arrays in and out; the GIL is released while the library computes; a failed call
// raises ValueError (bad argument, no dance possible), OSError (files) or MemoryError with the
// library's one-line message, the command line's own.
#include <dancenet/dancenet.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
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
    const T* p = nullptr;
    size_t n = 0;
    check(get(d_, &p, &n));
    py::array_t<T> out(shape);
    std::copy(p, p + n, out.mutable_data());
    return out;
  }

  const dancenet_dance* get() const { return d_; }
  const dancenet_dance_info& info() const { return info_; }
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

std::unique_ptr<Dance> generate(const Music& music, std::optional<double> rate, uint64_t seed, const ModelArg& model,
                                int fps, float variation) {
  std::shared_ptr<Model> m;
  if (const auto* path = std::get_if<std::string>(&model)) m = std::make_shared<Model>(*path);
  else if (const auto* given = std::get_if<std::shared_ptr<Model>>(&model)) m = *given;
  else m = default_model();
  dancenet_options o;
  check(dancenet_options_init(&o));
  o.seed = seed;
  o.fps = fps;
  o.variation = variation;
  dancenet_dance* d = nullptr;
  if (const auto* path = std::get_if<std::string>(&music)) {
    if (rate) throw py::value_error("rate is for samples; a file has its own");
    call([&] { return dancenet_generate_file(m->get(), path->c_str(), &o, &d); });
  } else {
    const Pcm p = pcm_of(std::get<py::array>(music));
    const double r = rate_of(rate);
    call([&] { return dancenet_generate_pcm(m->get(), p.data.data(), p.frames, p.channels, r, &o, &d); });
  }
  return std::make_unique<Dance>(d);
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
          "generate(music, rate=None, seed=0, model=None, fps=30, variation=0.25) -> Dance\n\n"
          "`music`: a file path, or samples (1-D mono or 2-D frames x channels) with their `rate` in Hz. "
          "`model`: None (the default model), a checkpoint path or a dancenet.Model. The same song, "
          "seed and model give the dance `dancenet generate --seed` writes. Raises ValueError (no beat, "
          "bad samples or options) or OSError (an unreadable song or model).");

  mod.def(
      "export",
      [](const Dance& d, const std::string& path, const std::string& sampling) {
        const dancenet_sampling s = sampling_of(sampling);
        call([&] { return dancenet_export_file(d.get(), path.c_str(), s); });
      },
      py::arg("dance"), py::arg("path"), py::arg("sampling") = "linear",
      "export(dance, path, sampling='linear')\n\n"
      "Writes the dance in the format the extension names (.glb, .gltf, .fbx, .bvh, .json, .png, .html), atomically; "
      "byte for byte what `dancenet generate` writes. sampling='curves': glTF CUBICSPLINE keys.");
}
