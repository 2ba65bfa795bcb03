// umbra._core.evaluate: `umbra eval` in this process. The team-wide numbers
// come out as numpy arrays built straight from the C++ result; json() gives
// the CLI's whole object (per-agent constraints and all) when asked for.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <limits>

#include "bindings.h"
#include "umbra/core/team_evaluation.h"
#include "umbra/report/json_encoding.h"

namespace umbra::python {
namespace {

using Positions = py::array_t<double, py::array::c_style | py::array::forcecast>;

TeamPlacement ToPlacement(const std::vector<int>& ids, const Positions& positions) {
  if (positions.ndim() != 2 || positions.shape(1) != 2 ||
      positions.shape(0) != static_cast<py::ssize_t>(ids.size())) {
    throw std::invalid_argument("positions: expected an array of shape (" +
                                std::to_string(ids.size()) + ", 2)");
  }
  TeamPlacement placement;
  auto view = positions.unchecked<2>();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    placement.ids.emplace_back(ids[i]);
    placement.positions.emplace_back(view(i, 0), view(i, 1));
  }
  return placement;
}

// (n, 2): one point per agent, NaN where there is none.
template <typename Field>
py::array_t<double> Points(const TeamEvaluation& e, Field field) {
  const std::size_t n = e.placement.ids.size();
  py::array_t<double> out({static_cast<py::ssize_t>(n), py::ssize_t{2}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i) {
    const std::optional<Vec2> p = field(i);
    view(i, 0) = p ? p->x() : std::numeric_limits<double>::quiet_NaN();
    view(i, 1) = p ? p->y() : std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

// (n,): one number per agent.
template <typename T, typename Field>
py::array_t<T> Values(const TeamEvaluation& e, Field field) {
  const std::size_t n = e.placement.ids.size();
  py::array_t<T> out(static_cast<py::ssize_t>(n));
  auto view = out.template mutable_unchecked<1>();
  for (std::size_t i = 0; i < n; ++i) view(i) = static_cast<T>(field(i));
  return out;
}

py::list Cells(const TeamEvaluation& e) {
  py::list cells;
  for (const AgentTerms& a : e.evaluation.agents) {
    const std::vector<Vec2>& v = a.cell.vertices();
    py::array_t<double> cell({static_cast<py::ssize_t>(v.size()), py::ssize_t{2}});
    auto view = cell.mutable_unchecked<2>();
    for (std::size_t k = 0; k < v.size(); ++k) {
      view(k, 0) = v[k].x();
      view(k, 1) = v[k].y();
    }
    cells.append(cell);
  }
  return cells;
}

TeamEvaluation Evaluate(const Scenario& scenario, const std::vector<int>& ids,
                        const Positions& positions) {
  const TeamPlacement placement = ToPlacement(ids, positions);
  py::gil_scoped_release release;
  return EvaluateTeam(scenario, placement, "positions");
}

using Agent = std::size_t;
using Class = py::class_<TeamEvaluation>;

// A read-only (n, 2) property: field(e, i) is agent i's point (or nullopt).
template <typename Field>
void PointsProperty(Class& c, const char* name, Field field) {
  c.def_property_readonly(name, [field](const TeamEvaluation& e) {
    return Points(e, [&](Agent i) { return std::optional<Vec2>(field(e, i)); });
  });
}

// A read-only (n,) property of dtype T.
template <typename T, typename Field>
void ValuesProperty(Class& c, const char* name, Field field) {
  c.def_property_readonly(name, [field](const TeamEvaluation& e) {
    return Values<T>(e, [&](Agent i) { return field(e, i); });
  });
}

}  // namespace

void BindEvaluate(py::module_& module) {
  using E = const TeamEvaluation&;
  Class c(module, "TeamEvaluation", "One `umbra eval` of a team, in C++.");
  c.def_property_readonly("H", [](E e) { return e.evaluation.H; })
      .def_property_readonly("coverage", [](E e) { return e.evaluation.coverage; })
      .def_property_readonly("exposure", [](E e) { return e.evaluation.exposure; })
      .def_property_readonly("point_exposure", [](E e) { return e.evaluation.point_exposure; })
      .def_property_readonly("J", [](E e) { return e.evaluation.J; })
      .def_property_readonly("cells", &Cells)
      .def("json", [](E e) {
        return JsonToPython(report::EvaluationToJson(e.placement.ids, e.placement.positions,
                                                     e.evaluation, e.controls));
      });
  const auto terms = [](E e, Agent i) -> const AgentTerms& { return e.evaluation.agents[i]; };
  PointsProperty(c, "positions", [](E e, Agent i) { return e.placement.positions[i]; });
  PointsProperty(c, "gradients", [=](E e, Agent i) { return terms(e, i).gradient; });
  PointsProperty(c, "directions", [](E e, Agent i) { return e.controls[i].projection.direction; });
  PointsProperty(c, "centroids1", [=](E e, Agent i) { return terms(e, i).interest.Centroid(); });
  PointsProperty(c, "centroids2", [=](E e, Agent i) { return terms(e, i).avoid.Centroid(); });
  PointsProperty(c, "point_exposure_gradients",
                 [=](E e, Agent i) { return terms(e, i).point_exposure_gradient; });
  ValuesProperty<std::int64_t>(c, "ids", [](E e, Agent i) { return e.placement.ids[i].value(); });
  ValuesProperty<double>(c, "masses1", [=](E e, Agent i) { return terms(e, i).interest.mass; });
  ValuesProperty<double>(c, "masses2", [=](E e, Agent i) { return terms(e, i).avoid.mass; });
  ValuesProperty<double>(c, "point_exposures",
                         [=](E e, Agent i) { return terms(e, i).point_exposure; });
  ValuesProperty<double>(c, "normalized_directions_m",
                         [](E e, Agent i) { return e.controls[i].normalized_direction_m; });
  ValuesProperty<bool>(c, "kkt", [](E e, Agent i) { return e.controls[i].projection.kkt; });
  module.def("evaluate", &Evaluate, py::arg("scenario"), py::arg("ids"), py::arg("positions"),
             "`umbra eval` for robots `ids` at `positions` ((n, 2), metres). Raises ValueError "
             "naming the robot that is not in the mission, outside the region or overlapping.");
}

}  // namespace umbra::python
