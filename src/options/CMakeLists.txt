# Named options of every run type and the requests they fill (text in, validated runs out).
rheochaos_add_module(options DEPENDS recording sweep
  SOURCES option_table.cpp model_options.cpp run_options.cpp analysis_options.cpp dynamics_options.cpp
          dem_options.cpp common_options.cpp option_file.cpp fit_options.cpp
  PRIVATE_LIBS tomlplusplus::tomlplusplus)
