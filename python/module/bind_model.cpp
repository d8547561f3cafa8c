// rheochaos.ModelSpec: the model as the CLI's model flags state it.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "rheochaos/model/model_spec.hpp"

namespace py = pybind11;

namespace rheochaos::python {

void bind_model(py::module_& m) {
  py::class_<model::ModelSpec>(m, "ModelSpec",
                               "The sigma-w model as the CLI's model flags state it (see the README).")
      .def(py::init<>())
      .def_readwrite("b", &model::ModelSpec::b)
      .def_readwrite("c", &model::ModelSpec::c)
      .def_readwrite("gamma", &model::ModelSpec::Gamma)
      .def_readwrite("law", &model::ModelSpec::law)
      .def_readwrite("a", &model::ModelSpec::a)
      .def_readwrite("a_c", &model::ModelSpec::a_c)
      .def_readwrite("phi_c", &model::ModelSpec::phi_c)
      .def_readwrite("phi_sigma", &model::ModelSpec::phi_sigma)
      .def_readwrite("phi_eta", &model::ModelSpec::phi_eta)
      .def_readwrite("beta", &model::ModelSpec::beta)
      .def_readwrite("table_phi", &model::ModelSpec::table_phi)
      .def_readwrite("table_a", &model::ModelSpec::table_a)
      .def_readwrite("negative_stress", &model::ModelSpec::negative_stress)
      .def_readwrite("relaxation", &model::ModelSpec::relaxation)
      .def_readwrite("brake_width", &model::ModelSpec::brake_width)
      .def("validate", [](const model::ModelSpec& s) { (void)s.build(); },
           "Raises ValueError naming the first bad parameter.")
      .def("describe", [](const model::ModelSpec& s) { return s.build().description(); },
           "One line describing the parameters, as in output-file metadata.");
}

}  // namespace rheochaos::python
