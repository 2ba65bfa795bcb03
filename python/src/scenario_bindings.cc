// umbra._core.Scenario: a validated mission, read-only; replace() makes a
// changed copy that passes the scenario file's validation again.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <optional>

#include "bindings.h"
#include "umbra/core/scenario.h"

namespace umbra::python {
namespace {

py::array_t<double> Points(const std::vector<Vec2>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{2}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    view(i, 0) = points[i].x();
    view(i, 1) = points[i].y();
  }
  return out;
}

// [{"weight": w, "mean": (2,), "covariance": (2, 2)}, ...]
py::list Components(const GaussianMixture& mixture) {
  py::list out;
  for (const GaussianComponent& c : mixture.components) {
    py::array_t<double> covariance({2, 2});
    auto view = covariance.mutable_unchecked<2>();
    for (int r = 0; r < 2; ++r) {
      for (int k = 0; k < 2; ++k) view(r, k) = c.covariance(r, k);
    }
    py::dict component;
    component["weight"] = c.weight;
    component["mean"] = Points({c.mean}).attr("reshape")(2);
    component["covariance"] = covariance;
    out.append(component);
  }
  return out;
}

std::vector<Vec2> ToPoints(
    const py::array_t<double, py::array::c_style | py::array::forcecast>& array,
    const std::string& field) {
  if (array.ndim() != 2 || array.shape(1) != 2) {
    throw std::invalid_argument(field + ": expected an array of shape (n, 2)");
  }
  auto view = array.unchecked<2>();
  std::vector<Vec2> points;
  for (py::ssize_t i = 0; i < array.shape(0); ++i) points.emplace_back(view(i, 0), view(i, 1));
  return points;
}

// The changed copy goes through the scenario file's parser, so it meets every
// rule a YAML mission meets and fails with the same messages.
Scenario Replace(
    const Scenario& scenario, std::optional<std::string> name, std::optional<double> k1,
    std::optional<double> k2,
    std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>> starts,
    std::optional<double> max_time_s, std::optional<double> path_exposure_weight) {
  Scenario changed = scenario;
  if (name) changed.name = *name;
  if (k1) changed.k1 = *k1;
  if (k2) changed.k2 = *k2;
  if (max_time_s) changed.controller.max_time_s = *max_time_s;
  if (path_exposure_weight) changed.controller.path_exposure_weight = *path_exposure_weight;
  if (starts) {
    const std::vector<Vec2> points = ToPoints(*starts, "starts");
    if (points.size() != changed.robots.size()) {
      throw std::invalid_argument("starts: " + std::to_string(points.size()) + " rows for " +
                                  std::to_string(changed.robots.size()) + " robots");
    }
    for (std::size_t i = 0; i < points.size(); ++i) changed.robots[i].start = points[i];
  }
  return ParseScenario(ScenarioToYaml(changed), "replace(" + scenario.name + ")");
}

}  // namespace

void BindScenario(py::module_& module) {
  py::class_<Scenario>(module, "Scenario",
                       "A validated mission (docs/scenario.md). Read-only; see replace().")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& source) {
            return ParseScenario(text, source);
          },
          py::arg("text"), py::arg("source") = "<string>",
          "Parses and validates scenario YAML. Raises ValueError \"SOURCE: FIELD (line L): "
          "PROBLEM\", the CLI's message.")
      .def_static(
          "load", [](const std::string& path) { return LoadScenario(path); }, py::arg("path"),
          "Reads and validates a scenario file. Raises ValueError with the CLI's message.")
      .def("to_yaml", &ScenarioToYaml,
           "Scenario-file YAML that parses back to this scenario (17 digits).")
      .def("replace", &Replace, py::kw_only(), py::arg("name") = py::none(),
           py::arg("k1") = py::none(), py::arg("k2") = py::none(), py::arg("starts") = py::none(),
           py::arg("max_time_s") = py::none(), py::arg("path_exposure_weight") = py::none(),
           "A copy with the given fields changed (starts: (n, 2) metres in robot order; "
           "max_time_s: s), "
           "validated as a scenario file is. Raises ValueError naming the field.")
      .def_readonly("name", &Scenario::name)
      .def_readonly("k1", &Scenario::k1, "Weight of coverage (φ1), > 0.")
      .def_readonly("k2", &Scenario::k2, "Weight of exposure (φ2), > 0.")
      .def_property_readonly(
          "ids",
          [](const Scenario& s) {
            std::vector<int> ids;
            for (const RobotSpec& robot : s.robots) ids.push_back(robot.id.value());
            return ids;
          },
          "Robot ids, in the scenario's robot order.")
      .def_property_readonly(
          "starts",
          [](const Scenario& s) {
            std::vector<Vec2> starts;
            for (const RobotSpec& robot : s.robots) starts.push_back(robot.start);
            return Points(starts);
          },
          "Start positions, (n, 2) float64, metres, in robot order.")
      .def_property_readonly(
          "radii", [](const Scenario& s) { return py::array_t<double>(py::cast(s.Radii())); },
          "Body radii, (n,) float64, metres.")
      .def_property_readonly(
          "max_speeds",
          [](const Scenario& s) {
            std::vector<double> speeds;
            for (std::size_t i = 0; i < s.robots.size(); ++i) speeds.push_back(s.MaxSpeedOf(i));
            return py::array_t<double>(py::cast(speeds));
          },
          "Speed limits, (n,) float64, m/s.")
      .def_property_readonly(
          "region", [](const Scenario& s) { return Points(s.region.vertices()); },
          "The convex region E: vertices (m, 2) float64, metres, counter-clockwise.")
      .def_property_readonly(
          "interest", [](const Scenario& s) { return Components(s.interest); },
          "φ1's components: [{'weight', 'mean' (2,) m, 'covariance' (2, 2) m²}].")
      .def_property_readonly(
          "avoid", [](const Scenario& s) { return Components(s.avoid); },
          "φ2's components (the observers), as interest.")
      .def_property_readonly(
          "max_time_s", [](const Scenario& s) { return s.controller.max_time_s; },
          "Simulated time budget, s.")
      .def_property_readonly(
          "rate_hz", [](const Scenario& s) { return s.controller.rate_hz; },
          "Control rate, Hz (Δt = 1/rate_hz).")
      .def_property_readonly(
          "path_exposure_weight",
          [](const Scenario& s) { return s.controller.path_exposure_weight; },
          "k3 of J = H - k3·Σφ2(x_i).")
      .def("__repr__", [](const Scenario& s) {
        return "<umbra.Scenario '" + s.name + "': " + std::to_string(s.robots.size()) +
               " robots, " + std::to_string(s.region.size()) + "-gon, k1 " + std::to_string(s.k1) +
               ", k2 " + std::to_string(s.k2) + ">";
      });
}

}  // namespace umbra::python
