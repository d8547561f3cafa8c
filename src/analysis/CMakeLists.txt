target_sources(rheochaos PRIVATE
  critical_points.cpp
  linear_stability.cpp
  discrete_spectrum.cpp
  phase_diagram.cpp)
