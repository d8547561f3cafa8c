# One library per module, added in the order of the layering (each may use only the modules
# it DEPENDS on, transitively; cmake/RheochaosModules.cmake checks every #include):
#
#   base ← numerics ← ode
#   base ← model ← stability        (model, numerics)
#   model, numerics, ode, stability ← pde ← analysis   (runs and time series: spectra, peaks,
#                                                      sampling, Lyapunov exponents, classification)
#   base ← io          base, numerics ← dem          (apart from the model)
#   dem, io, pde, stability, analysis, fit ← recording  (files of runs, analyses and fits)
#   stability, analysis, fit, recording, sweep ← reports   (JSON forms of results, for the CLI and Python)
#   model, numerics, pde ← fit       (least squares, flow-curve and Γ fits; io readers joined in apps)
#   analysis, io ← sweep             (grids of classified runs: threads, MPI, resumable files)
#   recording, sweep ← options       (every run type's named options: names, help, defaults,
#                                     validation; the CLI's flags, config files, Python keywords)
#
# The umbrella target rheochaos::rheochaos links all of them.
add_subdirectory(base)
add_subdirectory(numerics)
add_subdirectory(ode)
add_subdirectory(model)
add_subdirectory(stability)
add_subdirectory(pde)
add_subdirectory(analysis)
add_subdirectory(io)
add_subdirectory(dem)
add_subdirectory(fit)
add_subdirectory(recording)
add_subdirectory(sweep)
add_subdirectory(options)
add_subdirectory(reports)
