// umbra._core.simulate: `umbra simulate` in memory. The arrays of the result
// are read-only views of its record (no copies).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>

#include "bindings.h"
#include "umbra/core/simulation.h"
#include "umbra/report/simulation_record.h"

namespace umbra::python {
namespace {

// A finished simulation: its scenario, record, summary.json and figure.svg.
// Not movable: the record points at the scenario.
struct SimulationResult {
  explicit SimulationResult(const Scenario& s) : scenario(s), record(scenario) {}
  SimulationResult(const SimulationResult&) = delete;
  SimulationResult& operator=(const SimulationResult&) = delete;

  Scenario scenario;
  report::SimulationRecord record;
  report::RunSummary summary;
  std::string figure_svg;
};

// Ctrl-C reaches Python between steps: raises KeyboardInterrupt.
void CheckSignals() {
  py::gil_scoped_acquire acquire;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

std::unique_ptr<SimulationResult> Simulate(const Scenario& scenario, int shading_cells) {
  if (shading_cells < 0 || shading_cells > 400) {
    throw std::invalid_argument("shade: " + std::to_string(shading_cells) + " is not in [0, 400]");
  }
  auto result = std::make_unique<SimulationResult>(scenario);
  py::gil_scoped_release release;
  const auto wall_start = std::chrono::steady_clock::now();
  const auto wall_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  Simulation sim(result->scenario);
  result->record.Append(sim);
  double last_check_s = 0.0;
  while (sim.time_s() < result->scenario.controller.max_time_s && sim.Step()) {
    result->record.Append(sim);
    if (wall_s() - last_check_s > 0.1) {
      CheckSignals();
      last_check_s = wall_s();
    }
  }
  result->figure_svg =
      report::SimulationFigure(result->scenario, sim, result->record, shading_cells);
  result->summary =
      report::SimulationSummary(result->scenario, sim, result->record, wall_s(), false);
  return result;
}

// A read-only view of `values` shaped `shape`, owned by `owner`.
py::array View(const std::vector<double>& values, std::vector<py::ssize_t> shape,
               const py::object& owner) {
  py::array out(py::dtype::of<double>(), shape, values.data(), owner);
  py::detail::array_proxy(out.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return out;
}

py::array Column(const py::object& self,
                 const std::vector<double>& (report::SimulationRecord::*column)() const) {
  const SimulationResult& result = self.cast<const SimulationResult&>();
  const std::vector<double>& values = (result.record.*column)();
  return View(values, {static_cast<py::ssize_t>(values.size())}, self);
}

}  // namespace

void BindSimulate(py::module_& module) {
  using report::SimulationRecord;
  py::class_<SimulationResult>(module, "SimulationResult",
                               "A finished `umbra simulate` run, in memory.")
      .def_property_readonly("scenario", [](const SimulationResult& r) { return r.scenario; })
      .def_property_readonly(
          "times", [](py::object self) { return Column(self, &SimulationRecord::times_s); })
      .def_property_readonly("trajectory",
                             [](py::object self) {
                               const SimulationResult& r = self.cast<const SimulationResult&>();
                               return View(r.record.positions_m(),
                                           {static_cast<py::ssize_t>(r.record.frames()),
                                            static_cast<py::ssize_t>(r.record.robots()), 2},
                                           self);
                             })
      .def_property_readonly("H",
                             [](py::object self) { return Column(self, &SimulationRecord::h); })
      .def_property_readonly(
          "coverage", [](py::object self) { return Column(self, &SimulationRecord::coverage); })
      .def_property_readonly(
          "exposure", [](py::object self) { return Column(self, &SimulationRecord::exposure); })
      .def_property_readonly(
          "exposure_rate",
          [](py::object self) { return Column(self, &SimulationRecord::exposure_rate); })
      .def_property_readonly("J",
                             [](py::object self) { return Column(self, &SimulationRecord::j); })
      .def_property_readonly(
          "summary", [](const SimulationResult& r) { return JsonToPython(r.summary.ToJson()); })
      .def_property_readonly("figure_svg", [](const SimulationResult& r) { return r.figure_svg; })
      .def(
          "write",
          [](const SimulationResult& r, const std::string& dir) {
            py::gil_scoped_release release;
            report::WriteSimulationRun(dir, r.scenario, r.record, r.figure_svg, r.summary);
          },
          py::arg("dir"), "Writes the run directory `umbra simulate --out DIR` writes.");
  module.def("simulate", &Simulate, py::arg("scenario"), py::arg("shade") = 0,
             "Runs `umbra simulate` in this process (the GIL released between signal checks).");
}

}  // namespace umbra::python
