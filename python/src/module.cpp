// The Python binding of ScriptSession: module relact._relact (the package relact wraps it).
// Waits release the GIL and wake every 50 ms to run Python's signal handlers, so that Ctrl+C
// reaches the kernel (docs/activities.md) and other Python threads go on while the kernel works.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "ScriptSession.h"
#include "common/InputError.h"
#include "core/PluginLibrary.h"

namespace py = pybind11;
using relact::internal::ClockMode;
using relact::internal::InputError;
using relact::internal::ScriptSession;
using relact::internal::SessionError;
using relact::internal::SessionOptions;
using relact::internal::WaitCondition;
using relact::internal::WaitStatus;

namespace {

/// The package's exception classes (relact.Error, InputError, Timeout), set once at import.
/// Held for the life of the process: a static py::object would be released after Python is gone.
struct ExceptionTypes {
  PyObject* error = PyExc_RuntimeError;
  PyObject* input = PyExc_ValueError;
  PyObject* timeout = PyExc_TimeoutError;
};
ExceptionTypes exceptionTypes;

struct TimeoutError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void setExceptionTypes(py::object error, py::object input, py::object timeout) {
  exceptionTypes.error = error.release().ptr();
  exceptionTypes.input = input.release().ptr();
  exceptionTypes.timeout = timeout.release().ptr();
}

ClockMode clockFrom(const std::string& name) {
  if (name == "lockstep") return ClockMode::Lockstep;
  if (name == "realtime") return ClockMode::Realtime;
  throw InputError("relact.open", 0, 0,
                   "clock must be \"lockstep\" or \"realtime\", got \"" + name + "\"");
}

std::string formatSeconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", s);
  return text;
}

/// Kernel seconds at which a wait gives up: timeout from now, or else the scenario's timeout.
double deadlineFor(const ScriptSession& session, std::optional<double> timeout) {
  if (timeout) {
    if (!(*timeout >= 0) || std::isinf(*timeout))
      throw InputError("relact", 0, 0, "timeout must be a finite number of seconds >= 0");
    return session.time() + *timeout;
  }
  return session.scenarioTimeout() > 0 ? session.scenarioTimeout() : -1.0;
}

/// Runs a wait with the GIL released; raises Timeout, Error or the signal handler's exception.
void waitFor(ScriptSession& session, WaitCondition condition, const std::string& what) {
  const double started = session.time();
  const double deadline = condition.deadline;
  const std::uint64_t id = session.beginWait(std::move(condition));
  WaitStatus status = WaitStatus::Pending;
  while (true) {
    {
      py::gil_scoped_release released;
      status = session.block(id, 0.05);
    }
    if (status != WaitStatus::Pending) break;
    if (PyErr_CheckSignals() != 0) {
      session.endWait(id);
      throw py::error_already_set();
    }
  }
  session.endWait(id);
  switch (status) {
    case WaitStatus::Done: return;
    case WaitStatus::Timeout:
      throw TimeoutError(what + ": nothing after " + formatSeconds(deadline - started) +
                         " s of kernel time (now " + formatSeconds(session.time()) + " s)");
    default: {
      const std::string why = session.failure();
      throw SessionError(what + ": " + (why.empty() ? "the session was closed" : why));
    }
  }
}

std::optional<std::string> waitForActivity(ScriptSession& session, const std::string& activity,
                                           std::optional<double> timeout) {
  WaitCondition c;
  c.kind = WaitCondition::Kind::ActivityChange;
  c.activity = activity;
  c.deadline = deadlineFor(session, timeout);
  waitFor(session, c, "waitForActivity(" + activity + ")");
  return session.activityState(activity);
}

std::string waitForFacts(ScriptSession& session, const std::vector<std::string>& patterns,
                         std::optional<double> timeout) {
  if (patterns.empty()) throw InputError("waitFor", 0, 0, "no fact to wait for");
  WaitCondition c;
  c.kind = WaitCondition::Kind::FactHolds;
  c.patterns = patterns;
  c.deadline = deadlineFor(session, timeout);
  std::string what = "waitFor(";
  for (std::size_t i = 0; i < patterns.size(); ++i) what += (i ? ", " : "") + patterns[i];
  waitFor(session, c, what + ")");
  // The fact that holds, with its parameters (an error's msg): the first pattern that matches.
  for (const std::string& pattern : patterns) {
    std::vector<std::string> found = session.query(pattern);
    if (!found.empty()) {
      session.noteSeen(found.front());
      return found.front();
    }
  }
  return patterns.front();  // realtime: it held when the wait ended and is gone again
}

void sleepKernel(ScriptSession& session, double seconds) {
  if (!(seconds >= 0) || std::isinf(seconds))
    throw InputError("sleep", 0, 0, "seconds must be a finite number >= 0");
  WaitCondition c;
  c.kind = WaitCondition::Kind::Time;
  c.deadline = session.time() + seconds;
  waitFor(session, c, "sleep(" + formatSeconds(seconds) + ")");
}

std::unique_ptr<ScriptSession> openSession(const std::string& scenario,
                                           std::optional<std::string> clock, bool rules,
                                           bool facts, const std::string& out,
                                           std::vector<std::string> pluginFolders, bool quiet) {
  SessionOptions o;
  o.scenarioFile = scenario;
  if (clock) o.clock = clockFrom(*clock);
  o.rules = rules;
  o.facts = facts;
  o.outputDir = out;
  o.pluginFolders = std::move(pluginFolders);
  o.quiet = quiet;
  py::gil_scoped_release released;  // loading builds the world and the plugins
  return std::make_unique<ScriptSession>(std::move(o));
}

void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const InputError& e) {
    PyErr_SetString(exceptionTypes.input, e.what());
  } catch (const TimeoutError& e) {
    PyErr_SetString(exceptionTypes.timeout, e.what());
  } catch (const SessionError& e) {
    PyErr_SetString(exceptionTypes.error, e.what());
  } catch (const relact::internal::PluginError& e) {
    PyErr_SetString(exceptionTypes.error, e.what());
  }
}

}  // namespace

PYBIND11_MODULE(_relact, m) {
  m.doc() = "relact's kernel for scripts; use the package relact, not this module";
  py::register_exception_translator(&translate);
  m.def("_set_exception_types", &setExceptionTypes);
  m.def("activity_key", &ScriptSession::activityKey, py::arg("text"),
        "The activity a fact names, as its tuple: '(KOMO){ specs=\"a.yaml\" }' -> '(KOMO)'.");

  py::class_<ScriptSession>(m, "Kernel")
      .def(py::init(&openSession), py::arg("scenario"), py::arg("clock") = py::none(),
           py::arg("rules") = true, py::arg("facts") = true, py::arg("out") = ".",
           py::arg("plugin_folders") = std::vector<std::string>{}, py::arg("quiet") = false)
      .def("fact", &ScriptSession::fact, py::arg("text"))
      .def("is_true", &ScriptSession::isTrue, py::arg("text"))
      .def("query", &ScriptSession::query, py::arg("pattern"))
      .def("facts", &ScriptSession::facts)
      .def("origin", &ScriptSession::origin, py::arg("fact"))
      .def("scenario_facts", &ScriptSession::scenarioFacts)
      .def("events",
           [](const ScriptSession& s) {
             py::list out;
             for (const auto& e : s.events())
               out.append(py::make_tuple(e.time, e.added ? "add" : "del", e.fact));
             return out;
           })
      .def("time", &ScriptSession::time)
      .def_property_readonly("lockstep", &ScriptSession::lockstep)
      .def_property_readonly("scenario_timeout", &ScriptSession::scenarioTimeout)
      .def("activity_state", &ScriptSession::activityState, py::arg("activity"))
      .def("wait_for_activity", &waitForActivity, py::arg("activity"),
           py::arg("timeout") = py::none())
      .def("wait_for", &waitForFacts, py::arg("patterns"), py::arg("timeout") = py::none())
      .def("sleep", &sleepKernel, py::arg("seconds"))
      .def("interrupt", &ScriptSession::interrupt)
      .def("close", &ScriptSession::close, py::call_guard<py::gil_scoped_release>())
      .def_property_readonly("closed", &ScriptSession::closed)
      .def("failure", &ScriptSession::failure);
}
