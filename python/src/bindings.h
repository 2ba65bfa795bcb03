// umbra._core: the C++ side of the Python package (pybind11). The pure-Python
// package in python/umbra wraps it; users import `umbra`, not this.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace umbra::python {

namespace py = pybind11;

/// The JSON value as Python objects (dict, list, float, int, bool, str,
/// None); numbers keep their exact double or integer value.
py::object JsonToPython(const nlohmann::json& value);

void BindScenario(py::module_& module);
void BindEvaluate(py::module_& module);
void BindSimulate(py::module_& module);

}  // namespace umbra::python
