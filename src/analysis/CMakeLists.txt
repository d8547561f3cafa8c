# Analysis of runs and time series: power spectra (FFTW through numerics), peaks, power-law
# backgrounds, sampling checks; Lyapunov exponents (tangent-linear equations through ode/),
# validation systems, the 0-1 test and classification.
rheochaos_add_module(analysis DEPENDS pde
  SOURCES uniform_series.cpp power_spectrum.cpp welch.cpp spectral_peaks.cpp log_binning.cpp
          background_fit.cpp sampling.cpp spectrum_report.cpp series_statistics.cpp
          dynamical_system.cpp test_systems.cpp tangent_problem.cpp lyapunov.cpp zero_one_test.cpp
          classification.cpp run_classification.cpp
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS GSL::gsl)
