# Observers and files that record runs: joins the run modules (dem, pde) with io.
rheochaos_add_module(recording DEPENDS dem pde io
  SOURCES dem_time_series.cpp dem_checkpoint_file.cpp flow_curve_file.cpp dem_recorder.cpp dem_summary.cpp
          dem_files.cpp pde_recorder.cpp pde_recorded_run.cpp)
