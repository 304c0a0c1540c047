// The occsim Python module (pybind11): runs, sweeps and body reports in the calling process,
// results as Python objects, channels as numpy arrays that view occsim's own buffer (no copy).
//   run(scene, set=None, out=None, render=False) -> Run: simulated as `occsim run` simulates it
//       (settle cache included); with `out`, also written there as `occsim run --out` writes a
//       run (frames only with render=True, no plots), and the channels read back from it.
//   sweep(scene, params, jobs=None, set=None) -> [Run]: every combination of the parameters'
//       values (the first varies slowest), `jobs` runs at a time on threads.
//   body(subject="p50", posture="guide_1", anthropometry=None) -> dict: `occsim body --format
//       json` (guide_1: standing).
// The simulations release the GIL; bad input raises occsim.InputError (a ValueError) with
// occsim's "FILE:LINE: key: problem (allowed ...)" text; Ctrl-C stops a run (KeyboardInterrupt).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "app/cli.h"
#include "app/isomme_export.h"
#include "app/isomme_writer.h"
#include "app/run_channels.h"
#include "app/run_command.h"
#include "app/simulated_scene.h"
#include "io/input_file.h"
#include "scenes/input_error.h"
#include "scenes/scene_file.h"

namespace py = pybind11;
using namespace occsim;

namespace {

// occsim.InputError, raised with occsim's own diagnostic text.
PyObject* input_error_type = nullptr;

[[noreturn]] void raise_input_error(std::string text) {
  while (!text.empty() && text.back() == '\n') text.pop_back();
  PyErr_SetString(input_error_type, text.c_str());
  throw py::error_already_set();
}

// One finished run as Python sees it.
struct Run {
  scenes::Scene scene;
  Channels channels;
  std::vector<SummaryValue> values;
  bool complete = true;
  std::string failure;
};

// Returns the unit of a channel from its name's suffix (occsim puts units in names).
std::string unit_of(const std::string& name) {
  static const std::pair<const char*, const char*> kSuffixes[] = {
      {"_rad_s", "rad/s"}, {"_mps2", "m/s^2"}, {"_mps", "m/s"}, {"_Nms", "N m s"}, {"_Ns", "N s"},
      {"_Nm", "N m"},      {"_deg", "deg"},    {"_kN", "kN"},   {"_mm", "mm"},     {"_m", "m"},
      {"_N", "N"},         {"_g", "g"},        {"_J", "J"},     {"_s", "s"}};
  for (const auto& [suffix, unit] : kSuffixes) {
    const std::string s(suffix);
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0)
      return unit;
  }
  return "1";  // quaternion parts and ratios
}

// Returns a --set override "key=value" for a Python value (TOML's spelling of it).
std::string override_text(const std::string& key, const py::handle& value) {
  std::function<std::string(const py::handle&)> toml = [&](const py::handle& v) -> std::string {
    if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
    if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v))
      return py::str(v).cast<std::string>();
    if (py::isinstance<py::str>(v)) return v.cast<std::string>();
    if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
      std::string text = "[";
      for (const py::handle& item : v) text += (text.size() > 1 ? ", " : "") + toml(item);
      return text + "]";
    }
    throw py::type_error("set[\"" + key + "\"]: " + py::repr(v).cast<std::string>() +
                         " is not a number, string, bool or list");
  };
  return key + "=" + toml(value);
}

std::vector<std::string> overrides(const std::optional<py::dict>& set) {
  std::vector<std::string> out;
  if (set)
    for (const auto& [k, v] : *set) out.push_back(override_text(py::str(k), v));
  return out;
}

// Polls Python's signal handlers (with the GIL) every 1000th time the simulation asks.
class PythonInterrupt {
 public:
  std::function<bool()> poll() {
    return [this] {
      if (interrupted_) return true;
      if (++calls_ % 1000 != 0) return false;
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {
        interrupted_ = true;
        PyErr_Clear();
      }
      return interrupted_.load();
    };
  }
  // Raises KeyboardInterrupt if a signal stopped the run.
  void raise_if_interrupted() const {
    if (interrupted_) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
      throw py::error_already_set();
    }
  }

 private:
  std::atomic<bool> interrupted_{false};
  std::atomic<long> calls_{0};
};

// Simulates a scene file with overrides, as occsim run does (call without the GIL); throws
// scenes::InputError.
Run simulate(const std::string& scene_path, const std::vector<std::string>& sets,
             PythonInterrupt& interrupt) {
  std::ostringstream warnings;
  app::SimulatedScene s =
      app::simulate_scene(scenes::read_scene_file(scene_path, sets), interrupt.poll(), warnings);
  return {std::move(s.scene), std::move(s.run.channels), std::move(s.values), s.run.complete,
          s.run.failure};
}

// Runs `occsim run` into `out` and reads its channels and summary back (exact: shortest digits).
Run run_into(const std::string& scene_path, const std::vector<std::string>& sets,
             const std::string& out, bool render) {
  std::vector<std::string> args = {"occsim", "run", scene_path, "--out", out, "--no-plot"};
  if (!render) args.push_back("--no-render");
  for (const std::string& s : sets) args.insert(args.end(), {"--set", s});
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream said, err;
  int code = 0;
  {
    py::gil_scoped_release released;
    code = app::run(static_cast<int>(argv.size()), argv.data(), said, err);
  }
  if (code == 2) raise_input_error(err.str());
  if (code != 0 && code != 3) throw std::runtime_error(err.str());
  const std::filesystem::path dir(out);
  Run r;
  r.scene = scenes::read_scene_file((dir / "scene.resolved.toml").string(), {});
  r.channels = app::read_run_channels(out);  // channels.csv or channels.npz
  const py::dict summary = py::module_::import("json").attr("loads")(
      io::read_own_file((dir / "summary.json").string()).value_or("{}"));
  // The results after the run's facts (scene ... wall_time_s), as simulate() gives them.
  const std::set<std::string> facts = {"scene", "complete",     "failure",    "sim_time_s",
                                       "steps", "settle_steps", "wall_time_s"};
  for (const auto& [k, v] : summary) {
    const std::string key = py::str(k);
    if (facts.count(key)) continue;
    r.values.push_back({key, v.is_none() ? std::nullopt : std::optional<double>(v.cast<double>())});
  }
  r.complete = code == 0;
  return r;
}

// Returns column `c` of the run owned by `owner` as a read-only numpy array viewing the run's
// row-major buffer (stride: one row), which keeps the run alive.
py::array column_of(const py::object& owner, std::size_t c) {
  const Run& r = owner.cast<const Run&>();
  const std::size_t columns = r.channels.names.size();
  py::array_t<double> column({r.channels.rows()}, {columns * sizeof(double)},
                             r.channels.values.data() + c, owner);
  py::detail::array_proxy(column.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return std::move(column);
}

// run.channels: a read-only mapping, channel name -> column_of (made when asked for).
struct ChannelMap {
  py::object owner;  // the Run
  const Channels& channels() const { return owner.cast<const Run&>().channels; }
  std::size_t index_of(const std::string& name) const {
    const std::vector<std::string>& n = channels().names;
    const auto it = std::find(n.begin(), n.end(), name);
    if (it == n.end()) throw py::key_error(name);
    return static_cast<std::size_t>(it - n.begin());
  }
};

}  // namespace

PYBIND11_MODULE(occsim, m) {
  m.doc() = "occsim: an articulated human body in vehicle crashes, spacewalks and swimming";
  static py::exception<scenes::InputError> input_error(m, "InputError", PyExc_ValueError);
  input_error_type = input_error.ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const scenes::InputError& e) {
      PyErr_SetString(input_error_type, e.what());
    }
  });

  py::class_<Run>(m, "Run", "A finished run: summary, channels (numpy views, SI or g units)")
      .def_property_readonly("scene", [](const Run& r) { return r.scene.name; })
      .def_property_readonly("complete", [](const Run& r) { return r.complete; })
      .def_property_readonly("failure", [](const Run& r) { return r.failure; })
      .def_property_readonly("summary",
                             [](const Run& r) {
                               py::dict d;
                               for (const SummaryValue& v : r.values)
                                 d[py::str(v.name)] =
                                     v.value ? py::object(py::float_(*v.value)) : py::none();
                               return d;
                             })
      .def_property_readonly(
          "channels", [](const py::object& self) { return ChannelMap{self}; },
          "name -> read-only numpy array viewing the run's buffer (no copy)")
      .def_property_readonly("time_s",
                             [](const py::object& self) {
                               return column_of(self, ChannelMap{self}.index_of("time_s"));
                             })
      .def_property_readonly("units",
                             [](const Run& r) {
                               py::dict d;
                               for (const std::string& n : r.channels.names)
                                 d[py::str(n)] = unit_of(n);
                               return d;
                             })
      .def(
          "to_isomme",
          [](const Run& r, const std::string& folder) {
            app::write_isomme(app::isomme_data_set(r.scene, r.channels, r.values), folder);
          },
          py::arg("folder"), "Writes the run as an ISO-MME data set into the folder");

  py::class_<ChannelMap>(m, "Channels", "A run's channels: name -> numpy array (read-only)")
      .def("__getitem__",
           [](const ChannelMap& c, const std::string& name) {
             return column_of(c.owner, c.index_of(name));
           })
      .def("__len__", [](const ChannelMap& c) { return c.channels().names.size(); })
      .def("__contains__",
           [](const ChannelMap& c, const std::string& name) {
             const std::vector<std::string>& n = c.channels().names;
             return std::find(n.begin(), n.end(), name) != n.end();
           })
      .def("keys", [](const ChannelMap& c) { return c.channels().names; })
      .def("__iter__", [](const ChannelMap& c) { return py::iter(py::cast(c.channels().names)); });

  m.def(
      "run",
      [](const std::string& scene, const std::optional<py::dict>& set,
         const std::optional<std::string>& out, bool render) {
        const std::vector<std::string> sets = overrides(set);
        if (out) return run_into(scene, sets, *out, render);
        if (render) throw py::value_error("render=True needs out=FOLDER for the frames");
        PythonInterrupt interrupt;
        Run r = [&] {
          py::gil_scoped_release released;
          return simulate(scene, sets, interrupt);
        }();
        interrupt.raise_if_interrupted();
        return r;
      },
      py::arg("scene"), py::arg("set") = py::none(), py::arg("out") = py::none(),
      py::arg("render") = false, "Runs a scene file (with --set overrides) and returns the Run");

  m.def(
      "sweep",
      [](const std::string& scene, const py::dict& params, std::optional<int> jobs,
         const std::optional<py::dict>& set) {
        // Every combination, the first parameter varying slowest (as occsim sweep's plan).
        std::vector<std::vector<std::string>> cases = {overrides(set)};
        for (const auto& [k, values] : params) {
          std::vector<std::vector<std::string>> grown;
          for (const std::vector<std::string>& c : cases)
            for (const py::handle& v : values) {
              grown.push_back(c);
              grown.back().push_back(override_text(py::str(k), v));
            }
          cases = std::move(grown);
        }
        const int threads = std::max(
            1, std::min<int>(jobs.value_or(static_cast<int>(std::thread::hardware_concurrency())),
                             static_cast<int>(cases.size())));
        std::vector<std::optional<Run>> runs(cases.size());
        std::vector<std::exception_ptr> errors(cases.size());
        std::atomic<std::size_t> next{0};
        PythonInterrupt interrupt;
        {
          py::gil_scoped_release released;
          std::vector<std::thread> pool;
          for (int t = 0; t < threads; ++t)
            pool.emplace_back([&] {
              for (std::size_t i = next++; i < cases.size(); i = next++) {
                try {
                  runs[i] = simulate(scene, cases[i], interrupt);
                } catch (...) {
                  errors[i] = std::current_exception();
                }
              }
            });
          for (std::thread& t : pool) t.join();
        }
        interrupt.raise_if_interrupted();
        for (const std::exception_ptr& e : errors)
          if (e) std::rethrow_exception(e);
        std::vector<Run> out;
        for (std::optional<Run>& r : runs) out.push_back(std::move(*r));
        return out;
      },
      py::arg("scene"), py::arg("params"), py::arg("jobs") = py::none(),
      py::arg("set") = py::none(),
      "Runs every combination of the parameters' values; returns the Runs in that order");

  m.def(
      "body",
      [](const std::optional<std::string>& subject, const std::string& posture,
         const std::optional<std::string>& anthropometry, const std::optional<double>& stature_m,
         const std::optional<double>& mass_kg, const std::string& model, const std::string& sex) {
        std::vector<std::string> args = {"occsim", "body",    "--posture", posture, "--format",
                                         "json",   "--model", model,       "--sex", sex};
        if (stature_m || mass_kg) {
          // Shortest round-trip digits: the subject is the one occsim body builds.
          for (const auto& [flag, v] :
               {std::pair{"--stature-m", stature_m}, {"--mass-kg", mass_kg}})
            if (v) args.insert(args.end(), {flag, py::str(py::float_(*v)).cast<std::string>()});
        } else if (anthropometry) {
          args.insert(args.end(), {"--anthropometry", *anthropometry});
        } else if (subject) {
          args.insert(args.end(), {"--subject", *subject});
        }
        std::vector<const char*> argv;
        for (const std::string& a : args) argv.push_back(a.c_str());
        std::ostringstream out, err;
        if (app::run(static_cast<int>(argv.size()), argv.data(), out, err) != 0)
          raise_input_error(err.str());
        return py::module_::import("json").attr("loads")(out.str());
      },
      py::arg("subject") = py::none(), py::arg("posture") = "guide_1",
      py::arg("anthropometry") = py::none(), py::arg("stature_m") = py::none(),
      py::arg("mass_kg") = py::none(), py::arg("model") = "hanavan15", py::arg("sex") = "male",
      "Returns the subject's segments, joints and whole-body properties (occsim body) for the "
      "model (hanavan15, huston17; subject p50 or m50 unless given); with stature_m and mass_kg, "
      "of a subject scaled from the composites of that sex");
}
