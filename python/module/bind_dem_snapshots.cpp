// rheochaos._dem_particles: the stress disk by disk (dem::particle_stresses) of the state in a
// DEM run's checkpoint — a snapshot at the time the run (or the segment resumed up to a given
// t_end) ended.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "bindings.hpp"
#include "numpy_arrays.hpp"
#include "rheochaos/dem/fields.hpp"
#include "rheochaos/dem/particle_stress.hpp"
#include "rheochaos/io/checkpoint.hpp"
#include "rheochaos/recording/dem_checkpoint_file.hpp"

namespace py = pybind11;

namespace rheochaos::python {

void bind_dem_snapshots(py::module_& m) {
  m.def(
      "_dem_particles",
      [](const std::string& path) {
        const std::filesystem::path file(path);
        if (!std::filesystem::is_regular_file(file)) {
          throw std::invalid_argument("checkpoint '" + path + "' does not exist");
        }
        const auto state = recording::dem_state(io::load_checkpoint(file), file);
        const auto s = dem::particle_stresses(state.simulation);
        const auto extent = dem::gradient_extent(state.simulation.particles, state.simulation.box);
        std::vector<double> group(s.group.size());
        for (std::size_t i = 0; i < group.size(); ++i) group[i] = static_cast<double>(s.group[i]);
        py::dict d;
        d["time"] = s.time;
        d["clock"] = state.clock;
        d["protocol"] = std::string(dem::to_string(state.protocol));
        d["lx"] = state.simulation.box.lx;
        d["ly"] = state.simulation.box.ly;
        d["y_range"] = py::make_tuple(extent.y0, extent.y1);
        d["x"] = to_numpy(s.x);
        d["y"] = to_numpy(s.y);
        d["radius"] = to_numpy(s.radius);
        d["group"] = to_numpy(std::move(group));
        d["area"] = to_numpy(s.area);
        d["sigma_xy"] = to_numpy(s.sigma_xy);
        d["pressure"] = to_numpy(s.pressure);
        return d;
      },
      py::arg("checkpoint"));
}

}  // namespace rheochaos::python
