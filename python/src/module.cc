#include "bindings.h"
#include "umbra/core/scenario.h"

namespace umbra::python {

// A scenario that does not parse or validate is the caller's bad input, as it
// is for the CLI (exit 2): ValueError with the CLI's message.
void TranslateScenarioErrors() {
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const ScenarioError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
}

}  // namespace umbra::python

PYBIND11_MODULE(_core, module) {
  module.doc() = "Umbra's exact maths and reference simulation (C++); use the `umbra` package.";
  umbra::python::TranslateScenarioErrors();
  umbra::python::BindScenario(module);
  umbra::python::BindEvaluate(module);
  umbra::python::BindSimulate(module);
}
