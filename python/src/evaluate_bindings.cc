// umbra._core.evaluate: `umbra eval --json` as Python objects.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "umbra/core/team_evaluation.h"
#include "umbra/report/json_encoding.h"

namespace umbra::python {
namespace {

TeamPlacement ToPlacement(const std::vector<int>& ids,
                          const py::array_t<double, py::array::c_style | py::array::forcecast>& positions) {
  if (positions.ndim() != 2 || positions.shape(1) != 2 || positions.shape(0) != static_cast<py::ssize_t>(ids.size())) {
    throw std::invalid_argument("positions: expected an array of shape (" + std::to_string(ids.size()) + ", 2)");
  }
  TeamPlacement placement;
  auto view = positions.unchecked<2>();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    placement.ids.emplace_back(ids[i]);
    placement.positions.emplace_back(view(i, 0), view(i, 1));
  }
  return placement;
}

py::object Evaluate(const Scenario& scenario, const std::vector<int>& ids,
                    const py::array_t<double, py::array::c_style | py::array::forcecast>& positions) {
  const TeamPlacement placement = ToPlacement(ids, positions);
  nlohmann::json out;
  {
    py::gil_scoped_release release;
    const TeamEvaluation result = EvaluateTeam(scenario, placement, "positions");
    out = report::EvaluationToJson(result.placement.ids, result.placement.positions, result.evaluation,
                                   result.controls);
  }
  return JsonToPython(out);
}

}  // namespace

void BindEvaluate(py::module_& module) {
  module.def("evaluate", &Evaluate, py::arg("scenario"), py::arg("ids"), py::arg("positions"),
             "The `umbra eval --json` object (dict) for robots `ids` at `positions` ((n, 2), metres). "
             "Raises ValueError naming the robot that is not in the mission, outside the region or overlapping.");
}

}  // namespace umbra::python
