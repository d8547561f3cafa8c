# Fitting the model to data: bounded nonlinear least squares (GSL multifit_nlinear, private),
# the flow-curve coefficients a(φ), b, c with their covariance, laws for a(φ), and Γ from the
# model's stress-step response (integrated through pde/).
rheochaos_add_module(fit DEPENDS model numerics pde analysis
  SOURCES least_squares.cpp gsl_multifit.cpp flow_curve_data.cpp flow_curve_fit.cpp power_law_fit.cpp model_units.cpp fit_report.cpp
          step_response.cpp gamma_fit.cpp flow_curve_study.cpp stress_run.cpp gamma_statistics_fit.cpp gamma_profile.cpp statistics_chi2.cpp serial_correlation.cpp
  PRIVATE_LIBS GSL::gsl Eigen3::Eigen)
