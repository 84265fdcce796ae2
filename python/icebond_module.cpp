// icebond._icebond: the CLI's `run` and `resume` in-process, over the same code (SceneRegistry,
// Parameters, RunContext, runScene, resumeRun), and the scenes' parameter declarations. The package
// python/icebond wraps it (docs/python.md).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <csignal>
#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <filesystem>
#include <optional>
#include <ostream>
#include <sstream>
#include <streambuf>
#include <string>
#include <utility>
#include <vector>

#include "common/file_error.h"
#include "common/state_stream.h"
#include "common/validation.h"
#include "runtime/checkpoint.h"
#include "runtime/parameters.h"
#include "runtime/scene_common.h"
#include "runtime/scene_registry.h"
#include "runtime/stepped_scene.h"

namespace py = pybind11;
using namespace icebond::scenes;

void bindWorld(py::module_& m);  // world_module.cpp

namespace {

// The run's log (progress lines, notes, warnings) one line at a time: to the Python callback, or to
// Python's sys.stderr (so a notebook shows it). Written from the running thread without the GIL.
class LineBuffer : public std::streambuf {
 public:
  explicit LineBuffer(py::object callback) : m_callback(std::move(callback)) {}
  // A callback that raised: its exception, to re-raise once the run has stopped.
  std::exception_ptr error() const { return m_error; }

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return 0;
    m_line.push_back(char(c));
    if (c == '\n') emit();
    return c;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    for (std::streamsize k = 0; k < n; ++k) overflow(static_cast<unsigned char>(s[k]));
    return n;
  }
  int sync() override {
    if (!m_line.empty()) emit();
    return 0;
  }

 private:
  void emit() {
    std::string line;
    line.swap(m_line);
    if (m_error) return;
    py::gil_scoped_acquire gil;
    try {
      if (m_callback.is_none()) {
        py::object err = py::module_::import("sys").attr("stderr");
        if (!err.is_none()) {
          err.attr("write")(line);
          err.attr("flush")();
        }
      } else {
        if (!line.empty() && line.back() == '\n') line.pop_back();
        m_callback(line);
      }
    } catch (...) {
      // stop the run as Ctrl-C would (checkpoint, summary), then re-raise
      m_error = std::current_exception();
      requestStop(SIGINT);
    }
  }

  py::object m_callback;
  std::string m_line;
  std::exception_ptr m_error;
};

// The run installs its own SIGINT/SIGTERM handlers (SignalGuard, via std::signal); this puts back
// Python's exact sigaction afterwards (flags and mask too, which std::signal does not keep).
class SignalScope {
 public:
  SignalScope() {
    sigaction(SIGINT, nullptr, &m_int);
    sigaction(SIGTERM, nullptr, &m_term);
  }
  ~SignalScope() { restore(); }
  void restore() {
    sigaction(SIGINT, &m_int, nullptr);
    sigaction(SIGTERM, &m_term, nullptr);
  }

 private:
  struct sigaction m_int {};
  struct sigaction m_term {};
};

// setThreadCount is process-wide (omp_set_num_threads); a run's count does not outlive the run.
class ThreadScope {
 public:
  ThreadScope() : m_before(threadCount()) {}
  ~ThreadScope() { setThreadCount(m_before); }

 private:
  int m_before;
};

// After the run has stopped on a signal and the handlers are Python's again: deliver the signal to
// them (the default SIGINT handler raises KeyboardInterrupt; SIGTERM's default ends the process, as
// the CLI's exit does). A handler that raises nothing leaves the exit code to the caller.
void redeliverSignal(int code) {
  if (code != 128 + SIGINT && code != 128 + SIGTERM) return;
  std::raise(code - 128);
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

// Runs `body` (a run or a resume) with the GIL released, the log to `progress`, and the signals and
// thread count restored afterwards; returns the exit code (0, or 128 + signal when the handler of
// that signal raised nothing).
template <class Body>
int runGuarded(py::object progress, Body&& body) {
  LineBuffer buffer(std::move(progress));
  std::ostream log(&buffer);
  int code = 0;
  {
    SignalScope signals;
    ThreadScope threads;
    {
      py::gil_scoped_release nogil;
      code = body(&log);
      log.flush();
    }
    signals.restore();
    if (buffer.error()) std::rethrow_exception(buffer.error());
  }
  redeliverSignal(code);
  return code;
}

int runPython(const std::string& sceneName, const std::string& out,
              const std::vector<std::pair<std::string, std::string>>& values, const std::string& config,
              int vtkEvery, int threads, double checkpointEvery, bool overwrite, bool quiet,
              py::object progress) {
  // the checks and their order are `icebond run`'s (cli/main.cpp)
  const SceneDefinition& scene = findSceneOrThrow(sceneName);
  Parameters params;
  scene.declare(params);
  if (out.empty()) throw icebond::ParameterError("run: --out DIR is required");
  checkRunOptions(scene, vtkEvery, threads, checkpointEvery);
  if (!config.empty()) params.loadIni(config);
  for (const auto& [key, value] : values) params.set(key, value);
  return runGuarded(std::move(progress), [&](std::ostream* log) {
    setThreadCount(threads);
    requireThreadsCanStart(threads);
    RunContext ctx{params, out, vtkEvery, threads, quiet, log, 0.0, ""};
    ctx.checkpointEvery = checkpointEvery;
    ctx.overwrite = overwrite;
    return runScene(scene, params, ctx);
  });
}

int resumePython(const std::string& dir, int threads, std::optional<double> duration, bool stability,
                 bool quiet, py::object progress) {
  if (dir.empty()) throw icebond::ParameterError("resume: give the run directory (icebond resume DIR)");
  return runGuarded(std::move(progress), [&](std::ostream* log) {
    ResumeOptions options;
    options.threads = threads;
    options.duration = duration;
    options.stability = stability;
    options.quiet = quiet;
    options.log = log;
    return resumeRun(dir, options);
  });
}

// A stepped scene (spar-ice, ...) whose time loop is the caller's: runSteppedScene's build, outputs
// and samples, with step(n) and record() from Python. Without checkpoints or progress lines.
class Scene {
 public:
  Scene(const std::string& sceneName, const std::string& out,
        const std::vector<std::pair<std::string, std::string>>& values, int vtkEvery, int threads, bool overwrite,
        py::object progress)
      : m_definition(findSceneOrThrow(sceneName)),
        m_buffer(std::make_unique<LineBuffer>(std::move(progress))),
        m_log(m_buffer.get()),
        m_ctx{m_params, out, vtkEvery, threads, true, &m_log, 0.0, m_definition.name},
        m_threads(threads) {
    if (!m_definition.makeStepped)
      throw icebond::ParameterError("scene '" + m_definition.name +
                                    "' is not a stepped scene: run it with icebond.run");
    if (out.empty()) throw icebond::ParameterError("run: --out DIR is required");
    checkRunOptions(m_definition, vtkEvery, threads, 0.0);
    m_definition.declare(m_params);
    for (const auto& [key, value] : values) m_params.set(key, value);
    m_ctx.overwrite = overwrite;
    m_scene = m_definition.makeStepped();
    guarded([&] {
      prepareRunFolder(m_definition, m_params, m_ctx);
      m_scene->build(m_ctx);
      m_scene->openOutputs(m_ctx, false);
      m_scene->record(0);
    });
    m_totalSteps = std::lround(m_scene->duration() / m_scene->timeStep());
    m_stepsPerSample = std::max(1L, std::lround(m_scene->outputInterval() / m_scene->timeStep()));
  }

  // n internal steps in C++ without the GIL (not past the scene's duration)
  void step(long n) {
    if (n < 0) throw icebond::ParameterError("step: n = " + std::to_string(n) + " must be >= 0");
    if (m_step + n > m_totalSteps)
      throw icebond::ParameterError("step: " + std::to_string(n) + " steps from step " + std::to_string(m_step) +
                                    " go past the scene's " + std::to_string(m_totalSteps) + " (its duration)");
    guarded([&] {
      for (long k = 0; k < n; ++k) m_scene->step();
    });
    m_step += n;
  }

  // one output sample over the steps since the previous one (as the CLI's loop records them)
  void record() {
    guarded([&] {
      m_scene->checkHealth();
      m_scene->record(m_step - m_recorded);
    });
    m_recorded = m_step;
  }

  // the outputs flushed and summary.ini written (complete when the duration was reached)
  void finish() {
    guarded([&] {
      m_scene->flushOutputs();
      m_scene->writeSummary(m_ctx, m_step == m_totalSteps);
    });
  }

  double time() const { return m_scene->time(); }
  double timeStep() const { return m_scene->timeStep(); }
  double duration() const { return m_scene->duration(); }
  double outputInterval() const { return m_scene->outputInterval(); }
  long stepCount() const { return m_step; }
  long totalSteps() const { return m_totalSteps; }
  long stepsPerSample() const { return m_stepsPerSample; }
  std::string progressText() const { return m_scene->progressText(); }
  std::string outDir() const { return m_ctx.outDir.string(); }

 private:
  // the GIL released and the run's thread count in force while C++ works
  template <class F>
  void guarded(F&& f) {
    ThreadScope threads;
    {
      py::gil_scoped_release nogil;
      setThreadCount(m_threads);
      f();
      m_log.flush();
    }
    if (m_buffer->error()) std::rethrow_exception(m_buffer->error());
  }

  const SceneDefinition& m_definition;
  Parameters m_params;
  std::unique_ptr<LineBuffer> m_buffer;
  std::ostream m_log;
  RunContext m_ctx;
  int m_threads;
  std::unique_ptr<SteppedScene> m_scene;
  long m_step = 0, m_recorded = 0, m_totalSteps = 0, m_stepsPerSample = 1;
};

const char* kindName(Parameters::Kind kind) {
  switch (kind) {
    case Parameters::Kind::Real:
      return "real";
    case Parameters::Kind::Integer:
      return "integer";
    case Parameters::Kind::Text:
      return "text";
  }
  return "?";
}

// Every parameter of a scene, as declared: key, kind, default, unit, range, choices, description.
py::list parameterList(const std::string& sceneName) {
  const SceneDefinition& scene = findSceneOrThrow(sceneName);
  Parameters params;
  scene.declare(params);
  py::list out;
  for (const auto& key : params.order()) {
    const auto& s = params.specs().at(key);
    py::dict d;
    d["key"] = s.key;
    d["kind"] = kindName(s.kind);
    d["default"] = s.value;
    d["unit"] = s.unit;
    d["description"] = s.description;
    if (s.kind == Parameters::Kind::Text) {
      d["choices"] = s.choices;
    } else {
      d["lo"] = s.lo;
      d["hi"] = s.hi;
      d["lo_inclusive"] = s.loInclusive;
      d["hi_inclusive"] = s.hiInclusive;
    }
    out.append(d);
  }
  return out;
}

// `icebond run SCENE --help`'s parameter lines
std::string helpText(const std::string& sceneName) {
  const SceneDefinition& scene = findSceneOrThrow(sceneName);
  Parameters params;
  scene.declare(params);
  std::ostringstream out;
  params.printHelp(out);
  return out.str();
}

py::list sceneList() {
  py::list out;
  const auto& reg = SceneRegistry::instance();
  for (const auto& name : reg.sceneNames()) {
    const SceneDefinition* s = reg.findScene(name);
    py::dict d;
    d["name"] = s->name;
    d["summary"] = s->summary;
    d["resumable"] = bool(s->makeStepped);
    d["writes_vtk"] = s->writesVtk;
    out.append(d);
  }
  return out;
}

py::dict checkpointInfo(const std::string& file) {
  const CheckpointHeader h = readCheckpointHeader(file);
  py::dict d;
  d["format_version"] = h.formatVersion;
  d["icebond_version"] = h.icebondVersion;
  d["scene"] = h.scene;
  d["threads"] = h.threads;
  return d;
}

}  // namespace

PYBIND11_MODULE(_icebond, m) {
  m.doc() = "IceBond's scenes and run loop in-process (use the package icebond)";
  m.attr("__version__") = ICEBOND_VERSION;

  // the C++ errors as Python's: a bad parameter is a ValueError (pybind11 already maps
  // std::invalid_argument, ParameterError's base), files and checkpoints are OSErrors
  static py::exception<icebond::CheckpointError> checkpointError(m, "CheckpointError", PyExc_OSError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const icebond::ParameterError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const icebond::CheckpointError& e) {
      PyErr_SetString(checkpointError.ptr(), e.what());
    } catch (const icebond::FileError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::filesystem::filesystem_error& e) {
      // (errno, message, path): Python picks the subclass (FileNotFoundError, PermissionError, ...)
      PyErr_SetObject(PyExc_OSError, py::make_tuple(e.code().value(), e.what(), e.path1().string()).ptr());
    }
  });

  m.def("run", &runPython, py::arg("scene"), py::arg("out"), py::arg("values"), py::arg("config") = "",
        py::arg("vtk_every") = 0, py::arg("threads") = 0, py::arg("checkpoint_every") = 0.0,
        py::arg("overwrite") = false, py::arg("quiet") = false, py::arg("progress") = py::none(),
        "icebond run: values are (key, text) pairs as --set gives them; returns the exit code");
  m.def("resume", &resumePython, py::arg("dir"), py::arg("threads") = 0, py::arg("duration") = py::none(),
        py::arg("stability") = false, py::arg("quiet") = false, py::arg("progress") = py::none(),
        "icebond resume DIR; returns the exit code");
  m.def("parameters", &parameterList, py::arg("scene"));
  m.def("scenes", &sceneList);
  m.def("help_text", &helpText, py::arg("scene"));
  m.def("checkpoint_header", &checkpointInfo, py::arg("file"));
  m.def("thread_count", &threadCount, "OpenMP threads in force");
  py::class_<Scene>(m, "Scene")
      .def(py::init<const std::string&, const std::string&, const std::vector<std::pair<std::string, std::string>>&,
                    int, int, bool, py::object>(),
           py::arg("scene"), py::arg("out"), py::arg("values"), py::arg("vtk_every") = 0, py::arg("threads") = 0,
           py::arg("overwrite") = false, py::arg("progress") = py::none())
      .def("step", &Scene::step, py::arg("n") = 1)
      .def("record", &Scene::record)
      .def("finish", &Scene::finish)
      .def_property_readonly("time", &Scene::time)
      .def_property_readonly("time_step", &Scene::timeStep)
      .def_property_readonly("duration", &Scene::duration)
      .def_property_readonly("output_interval", &Scene::outputInterval)
      .def_property_readonly("step_count", &Scene::stepCount)
      .def_property_readonly("total_steps", &Scene::totalSteps)
      .def_property_readonly("steps_per_sample", &Scene::stepsPerSample)
      .def_property_readonly("progress_text", &Scene::progressText)
      .def_property_readonly("out", &Scene::outDir);
  bindWorld(m);
}
