# Observers and files that record runs (DEM and PDE) and the files of the model commands: joins
# the run and model modules with io.
rheochaos_add_module(recording DEPENDS dem pde io stability analysis fit
  SOURCES dem_time_series.cpp dem_checkpoint_file.cpp flow_curve_file.cpp dem_recorder.cpp dem_summary.cpp
          dem_files.cpp dem_recorded_run.cpp stability_files.cpp pde_recorder.cpp pde_recorded_run.cpp
          spectrum_files.cpp fit_files.cpp flow_curve_fit_directory.cpp lammps_fit_input.cpp)
