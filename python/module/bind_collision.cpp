// rheochaos._dem_collide: the `dem collide` command — dem::simulate_collision (the full DEM
// machinery on two disks) and its closed form; the dict has the command's --json fields.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "rheochaos/dem/protocols.hpp"

namespace py = pybind11;

namespace rheochaos::python {

void bind_collision(py::module_& m) {
  m.def(
      "_dem_collide",
      [](double k, double eta, bool clip_attractive, double speed, double steps_per_contact) {
        dem::CollisionSettings s;  // as the CLI: k and eta for both directions
        s.contact.k_n = s.contact.k_t = k;
        s.contact.eta_n = s.contact.eta_t = eta;
        s.contact.clip_attractive = clip_attractive;
        s.speed = speed;
        s.steps_per_contact = steps_per_contact;
        dem::CollisionResult r;
        {
          py::gil_scoped_release release;
          r = dem::simulate_collision(s);
        }
        py::dict d;
        d["k"] = k;
        d["eta"] = eta;
        d["m_eff"] = r.m_eff;
        d["clip_attractive"] = clip_attractive;
        d["restitution"] = r.restitution;
        d["contact_time"] = r.contact_time;
        d["dt"] = r.dt;
        d["restitution_closed_form"] = r.closed_form ? py::object(py::float_(r.closed_form->restitution)) : py::none();
        d["contact_time_closed_form"] = r.closed_form ? py::object(py::float_(r.closed_form->contact_time)) : py::none();
        return d;
      },
      py::arg("k"), py::arg("eta"), py::arg("clip_attractive"), py::arg("speed"), py::arg("steps_per_contact"));
}

}  // namespace rheochaos::python
